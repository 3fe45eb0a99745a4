// The watchdog every backend calls each step: a state beyond what the robot can physically do
// stops the run with the step, the time, the quantity and the likely cause.
#include <catch2/catch.hpp>

#include "loop/analytic_backend.h"
#include "loop/state_check.h"
#include "physics/physics_backend.h"
#include "scenario/scenario.h"

using namespace amr;

namespace {
const std::string kSharp = AMRTWIN_SOURCE_DIR "/worlds/square_sharp_corners.yaml";

std::string stopMessage(const RunConfig& cfg, BackendResult (*run)(const RunConfig&)) {
  try {
    run(cfg);
  } catch (const RunDiverged& e) {
    return e.what();
  }
  FAIL("the run was not stopped");
  return "";
}
}  // namespace

TEST_CASE("the watchdog stops an analytic run whose step is far too large for its speed loop") {
  // The loader refuses dt = 0.5 s; a RunConfig built by hand is caught while it runs, where it
  // used to "drive" 1.8e9 m on the 4 m square.
  RunConfig cfg = loadScenario(kSharp).run;
  cfg.dt_s = 0.5;
  const std::string msg = stopMessage(cfg, runAnalytic);
  INFO(msg);
  CHECK(msg.find("run stopped at step") != std::string::npos);
  CHECK(msg.find("beyond its physical bound") != std::string::npos);
  CHECK(msg.find("time step too large for the wheel speed loop") != std::string::npos);
}

TEST_CASE("the watchdog names the step, time and quantity of an injected non-finite current") {
  const RunConfig cfg = loadScenario(kSharp).run;
  const StateCheck check(cfg, "test", false);
  std::array<WheelStep, kWheels> wheels{};
  CHECK_NOTHROW(check.step(6, 0.006, cfg.start, 0.1, 0.0, wheels));
  wheels[2].motor.i_end_A = std::numeric_limits<double>::quiet_NaN();
  try {
    check.step(7, 0.007, cfg.start, 0.1, 0.0, wheels);
    FAIL("not stopped");
  } catch (const RunDiverged& e) {
    const std::string msg = e.what();
    INFO(msg);
    CHECK(msg.find("test: run stopped at step 7 (t = 0.007 s): motor current [A] = nan") !=
          std::string::npos);
    CHECK(msg.find("likely cause") != std::string::npos);
  }
  wheels[2].motor.i_end_A = 0;
  wheels[1].w_rad_s = 1e6;  // far past 3x the no-load speed
  CHECK_THROWS_AS(check.step(8, 0.008, cfg.start, 0.1, 0.0, wheels), RunDiverged);
  wheels[1].w_rad_s = 0;
  Pose2 spun = cfg.start;
  spun.theta_rad += 100;  // 16 turns on a square that turns 3 quarter turns
  CHECK_THROWS_AS(check.step(9, 0.009, spun, 0.1, 0.0, wheels), RunDiverged);
}

TEST_CASE(
    "a physics run with a step too large for its contacts is stopped or flagged, never silent") {
  RunConfig cfg = loadScenario(kSharp).run;
  cfg.dt_s = 0.01;  // the ledger missed by -219 % here
  try {
    const BackendResult r = runPhysics(cfg);
    CHECK_FALSE(ledgerResidualWithinBound(r.ledger));
  } catch (const RunDiverged& e) {
    INFO(e.what());
    CHECK(std::string(e.what()).find("contact stiffness") != std::string::npos);
  }
}

TEST_CASE("the time-step limits of the default robot") {
  const RunConfig cfg = loadScenario(kSharp).run;
  const std::vector<StepLimit> limits = timeStepLimits(cfg, true);
  REQUIRE(limits.size() == 2);
  CHECK(limits[0].dt_max_s ==
        Approx(6.283185307179586 * std::sqrt(0.4 / 1e5) / kStepsPerContactPeriod));
  CHECK(limits[0].dt_max_s <= limits[1].dt_max_s);
  CHECK(cfg.dt_s <= limits[0].dt_max_s);  // the shipped scenarios pass their own checks
}
