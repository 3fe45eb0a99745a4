// The analytic parameters lumped from the description where a backend is built, and
// validate(RunConfig) at the backends' entry: values a backend cannot run with are refused naming
// the field.
#include <catch2/catch.hpp>
#include <limits>

#include "config/run_config_check.h"
#include "loop/analytic_backend.h"
#include "physics/physics_backend.h"
#include "scenario/scenario.h"

using namespace amr;
using Catch::Matchers::Contains;

namespace {
RunConfig defaultRun() {
  return loadScenario(AMRTWIN_SOURCE_DIR "/worlds/square_sharp_corners.yaml").run;
}
}  // namespace

TEST_CASE("lumpedAnalytic: the analytic parameters follow the description they are lumped from") {
  const RunConfig base = defaultRun();
  CHECK_NOTHROW(validate(base));
  const AnalyticParams a = lumpedAnalytic(base, Variant::Extended);
  CHECK(a.variant == Variant::Extended);
  CHECK(lumpedAnalytic(base, Variant::Paper).variant == Variant::Paper);
  CHECK(a.m_kg == base.robot.mass_kg);
  CHECK(a.g_m_s2 == base.world.gravity_m_s2);
  CHECK(a.mu_v == base.viscous_N_s_per_m);

  RunConfig payload = base;
  addPayload(payload, 5.0);  // the robot itself heavier
  CHECK(lumpedAnalytic(payload, Variant::Extended).m_kg == Approx(a.m_kg + 5.0));

  RunConfig slippery = base;
  slippery.floor.lateral_friction *= 0.4;  // μs is the wheel's times the floor's
  CHECK(lumpedAnalytic(slippery, Variant::Extended).mu_s == Approx(0.4 * a.mu_s));

  RunConfig rotor = base;
  rotor.motor.rotor_inertia_kgm2 += 1e-4;  // J = wheel spin + reflected rotor (a rotor a wheel)
  CHECK(lumpedAnalytic(rotor, Variant::Extended).wheel_inertia_kgm2 ==
        Approx(a.wheel_inertia_kgm2 + 1e-4));

  RunConfig law = base;
  useEllipse(law.physics, 0.5);
  const AnalyticParams e = lumpedAnalytic(law, Variant::Extended);
  CHECK(e.contact_law == ContactLaw::Ellipse);
  CHECK(e.longitudinal_friction_ratio == 0.5);

  RunConfig moon = base;
  moon.world.gravity_m_s2 = 1.62;
  CHECK(lumpedAnalytic(moon, Variant::Extended).g_m_s2 == 1.62);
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
  c.world.gravity_m_s2 = -9.81;
  CHECK_THROWS_WITH(validate(c), Contains("world.gravity_m_s2"));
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
