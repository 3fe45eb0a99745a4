// The analytic backend: the closed loop (loop/closed_loop.h) on the analytic plant
// (loop/analytic_plant.h) of cfg.variant, lumped from cfg's description. The controller's
// feed-forward is the plant's own inverse (model-matched); `RunConfig::feedforward` is the physics
// backend's choice.
#pragma once

#include <vector>

#include "config/run_config.h"
#include "loop/loop_control.h"
#include "results/run_result.h"

namespace amr {

// How the closed loop drives the analytic plant of cfg.variant.
LoopSetup analyticSetup(const RunConfig& cfg);

BackendResult runAnalytic(const RunConfig& cfg);

// The commanded pose trajectory: (1)-(3) integrated along the profile at step dt, the pose kept
// every `every` steps (and at the start and the end).
std::vector<Pose2> commandedPath(const Profile& profile, const Pose2& start, double dt_s,
                                 long every);
// Its end pose.
Pose2 integrateCommand(const Profile& profile, const Pose2& start, double dt_s);

}  // namespace amr
