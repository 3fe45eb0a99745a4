// A heavy robot whose CoM sits behind its wheel centres turning in place in contact physics
// (tests/data/heavy_pivot_square.yaml: the Husky's 6.6 cm CoM offset on urdf/husky_like.urdf, a
// 48 V maxon a wheel, derived gains, the paper's 1 m square at 2.7 rad/s and 6 rad/s²). Each turn
// in place pivots about the loaded rear axle, where the rear wheels' slip passes zero: there the
// per-wheel slip solve of the wheel-speed targets (loop/loop_control.h) can fail to meet its
// balances, and a target taken from its best iterate (up to 1e27 rad/s) drove the motors to
// ±48 V at every turn's end: 34 intervals at the voltage limit, the battery at 196 A and the
// side torques at ±460 N·m where the manoeuvre asks 12 A and 28 N·m of the extended model.
#include <catch2/catch.hpp>

#include "loop/analytic_backend.h"
#include "physics/physics_backend.h"
#include "scenario/scenario.h"

using namespace amr;

namespace {
// The physics battery current over the extended model's on the same plan. The model's torques
// are quasi-static; where the plan's yaw acceleration steps (0 ↔ ±6 rad/s² at a turn's start and
// end) its slip speeds step too, and the speed loop follows the step within its time constant
// with a torque kick of ~2 ms the model has not: 1.7 x measured (21.3 A against 12.4 A). Twice
// the model keeps that and fails a loop that rings or saturates (16 x before the fix).
constexpr double kPeakCurrentOverModel = 2.0;
}  // namespace

TEST_CASE("heavy CoM-offset robot: turns in place without saturating or current spikes",
          "[physics][control]") {
  RunConfig cfg = loadScenario(AMRTWIN_SOURCE_DIR "/tests/data/heavy_pivot_square.yaml").run;
  cfg.log_time_series = false;
  const BackendResult physics = runPhysics(cfg);
  cfg.variant = Variant::Extended;
  const BackendResult model = runAnalytic(cfg);
  INFO("physics peak battery current " << physics.peak_battery_current_A << " A, model "
                                       << model.peak_battery_current_A << " A");
  CHECK(physics.saturation.empty());
  CHECK(physics.peak_battery_current_A <= kPeakCurrentOverModel * model.peak_battery_current_A);
}
