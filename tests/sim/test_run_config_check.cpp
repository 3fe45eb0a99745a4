// validate(RunConfig) at the backends' entry: lumped analytic parameters that no longer describe
// the robot, and values a backend cannot run with, are refused naming the field.
#include <catch2/catch.hpp>
#include <limits>

#include "physics/physics_backend.h"
#include "scenario/scenario.h"
#include "sim/analytic_backend.h"
#include "sim/run_config_check.h"

using namespace amr;
using Catch::Matchers::Contains;

namespace {
RunConfig defaultRun() {
  return loadScenario(AMRTWIN_SOURCE_DIR "/worlds/square_sharp_corners.yaml").run;
}
}  // namespace

TEST_CASE("validate: the analytic parameters cannot drift from the robot, floor and motor") {
  const RunConfig base = defaultRun();
  CHECK_NOTHROW(validate(base));

  RunConfig heavy = base;
  heavy.analytic.m_kg += 5.0;  // the mass alone, the robot unchanged
  CHECK_THROWS_WITH(runAnalytic(heavy), Contains("analytic.m_kg") && Contains("as lumped from"));
  CHECK_THROWS_AS(runPhysics(heavy), InvalidRunConfig);

  RunConfig payload = base;
  addPayload(payload, 5.0);  // the robot itself heavier: consistent
  CHECK_NOTHROW(validate(payload));
  CHECK(payload.analytic.m_kg == Approx(base.analytic.m_kg + 5.0));

  RunConfig slippery = base;
  slippery.floor.lateral_friction = 0.4;  // the floor changed, μs not re-lumped
  CHECK_THROWS_WITH(validate(slippery), Contains("analytic.mu_s"));
  setRobot(slippery, slippery.robot);
  CHECK_NOTHROW(validate(slippery));

  RunConfig rotor = base;
  rotor.motor.rotor_inertia_kgm2 += 1e-4;  // J = wheel spin + reflected rotor
  CHECK_THROWS_WITH(validate(rotor), Contains("analytic.wheel_inertia_kgm2"));

  RunConfig law = base;
  law.physics.contact_law = ContactLaw::Pyramid;  // setContactLaw sets both
  CHECK_THROWS_WITH(validate(law), Contains("analytic.contact_law"));
}

TEST_CASE("validate: values a backend cannot run with are refused with the run and the field") {
  const RunConfig base = defaultRun();
  const double nan = std::numeric_limits<double>::quiet_NaN();

  RunConfig c = base;
  c.dt_s = 0;
  CHECK_THROWS_WITH(validate(c), Contains("run 'square_sharp_corners': dt_s = 0: expected"));
  c = base;
  c.dt_s = nan;
  CHECK_THROWS_WITH(runPhysics(c), Contains("dt_s = nan"));
  c = base;
  c.log_interval_s = 0;
  CHECK_THROWS_WITH(validate(c), Contains("log_interval_s"));
  c = base;
  c.profile = Profile();
  CHECK_THROWS_WITH(runAnalytic(c), Contains("profile"));
  c = base;
  c.analytic.g_m_s2 = -9.81;
  CHECK_THROWS_WITH(validate(c), Contains("analytic.g_m_s2"));
  c = base;
  c.driver.supply_V = 0;
  CHECK_THROWS_WITH(validate(c), Contains("driver.supply_V"));
  c = base;
  c.physics.solver_iterations = 0;
  CHECK_THROWS_WITH(runPhysics(c), Contains("physics.solver_iterations"));
  c = base;
  c.start.theta_rad = nan;
  CHECK_THROWS_WITH(validate(c), Contains("start.theta_rad"));
}
