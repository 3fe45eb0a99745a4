// The commanded pose trajectory: the profile's (v, ω) integrated by (1)-(3), with the lateral
// velocity the plan expects of the base frame (Profile::lateral), as a robot that followed it
// exactly would drive.
#pragma once

#include <vector>

#include "analytic/kinematics.h"
#include "trajectory/profile.h"

namespace amr {

// The commanded pose trajectory: (1)-(3) integrated along the profile at step dt, the pose kept
// every `every` steps (and at the start and the end).
std::vector<Pose2> commandedPath(const Profile& profile, const Pose2& start, double dt_s,
                                 long every);
// Its end pose.
Pose2 integrateCommand(const Profile& profile, const Pose2& start, double dt_s);

}  // namespace amr
