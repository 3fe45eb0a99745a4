#include "loop/analytic_backend.h"

#include "loop/analytic_plant.h"
#include "loop/closed_loop.h"

namespace amr {

LoopSetup analyticSetup(const RunConfig& cfg) {
  LoopSetup setup;
  setup.backend = {BackendId::Engine::Analytic, cfg.variant, cfg.pose_tracking};
  setup.feedforward =
      lumpedAnalytic(cfg, cfg.variant);  // model-matched: each variant inverts itself (16)-(21)
  return setup;
}

BackendResult runAnalytic(const RunConfig& cfg) {
  AnalyticPlant plant(cfg);
  return runClosedLoop(cfg, plant, analyticSetup(cfg));
}

}  // namespace amr
