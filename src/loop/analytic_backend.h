// The analytic backend: the closed loop (loop/closed_loop.h) on the analytic plant
// (loop/analytic_plant.h) of cfg.variant, lumped from cfg's description. The controller's
// feed-forward is the plant's own inverse (model-matched); `RunConfig::feedforward` is the physics
// backend's choice.
#pragma once

#include "config/run_config.h"
#include "loop/loop_control.h"
#include "results/run_result.h"

namespace amr {

// How the closed loop drives the analytic plant of cfg.variant.
LoopSetup analyticSetup(const RunConfig& cfg);

BackendResult runAnalytic(const RunConfig& cfg);

}  // namespace amr
