// The analytic backend: the commanded profile through the shared wheel controllers and motors
// into the lumped plant of eqs (14)-(15) and the kinematics (1)-(5). Wheels roll without slip:
// each wheel's speed follows from v, ω by (4)-(5). The controller's feed-forward is the plant's
// own inverse (model-matched); `RunConfig::feedforward` is the physics backend's choice.
#pragma once

#include <vector>

#include "sim/run_config.h"
#include "sim/run_result.h"

namespace amr {

BackendResult runAnalytic(const RunConfig& cfg);

// The commanded pose trajectory: (1)-(3) integrated along the profile at step dt, the pose kept
// every `every` steps (and at the start and the end).
std::vector<Pose2> commandedPath(const Profile& profile, const Pose2& start, double dt_s,
                                 long every);
// Its end pose.
Pose2 integrateCommand(const Profile& profile, const Pose2& start, double dt_s);

}  // namespace amr
