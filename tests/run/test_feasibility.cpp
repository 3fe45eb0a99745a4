// The feasibility search (run/feasibility.h): limits bounded by the floor's friction, lowered until
// contact physics follows them, and capped by a saturated skidpad circle.
#include <catch2/catch.hpp>

#include "physics/physics_backend.h"
#include "results/traction_check.h"
#include "run/feasibility.h"

using namespace amr;

namespace {
// The sharp square's first two legs and the corner between them (half the physics time of the
// square) on a slippery floor: the wheels' 0.5 times 0.05, pair μ 0.025, μ·g = 0.245 m/s².
Scenario slipperyLegs() {
  Scenario sc = loadScenario(AMRTWIN_SOURCE_DIR "/worlds/square_sharp_corners.yaml");
  sc.route.waypoints_m.resize(3);
  sc.run.floor.lateral_friction = 0.05;
  return sc;
}
}  // namespace

TEST_CASE("feasibility: a slippery floor lowers the limits, physics follows what is published",
          "[feasibility]") {
  const Scenario sc = slipperyLegs();
  const Feasibility model = findFeasibility(sc);
  REQUIRE(model.max_scale > 0);
  // The floor, not the motors, stops the model's search: the yaw ramp's share of the grip.
  CHECK(model.bound_by.rfind("the floor's friction", 0) == 0);
  const TractionLimits grip = tractionLimits(lumpedAnalytic(sc.run, Variant::Extended));
  CHECK(model.limits_at_max.a_max_m_s2 <= grip.accel_m_s2);
  CHECK(model.limits_at_max.alpha_max_rad_s2 <= grip.yaw_accel_rad_s2);
  const Feasibility f = physicsFollowed(sc, model);
  REQUIRE(f.max_scale > 0);
  CHECK(f.max_scale <= model.max_scale);
  CHECK(f.physics_failure.empty());
  // At the limits published, contact physics drives the route without a warning.
  RunConfig cfg = sc.run;
  cfg.profile = buildProfile(sc.route, f.limits_at_max);
  cfg.log_time_series = false;
  cfg.variant = Variant::Extended;
  const BackendResult r = runPhysics(cfg);
  CHECK(r.warnings.empty());
}

TEST_CASE("feasibility: a saturated circle caps the scale; below the search's floor, no limits",
          "[feasibility]") {
  const Scenario sc = loadScenario(AMRTWIN_SOURCE_DIR "/worlds/square_sharp_corners.yaml");
  SkidpadResult r;
  SkidpadCircle in_place, arc;
  in_place.w_cmd_rad_s = 1.0;
  in_place.steady = true;
  arc.radius_m = 0.5;
  arc.v_cmd_m_s = 0.2;
  arc.w_cmd_rad_s = 0.4;
  arc.steady = true;
  r.circles = {in_place, arc};
  std::string why;
  CHECK(saturatedCircleCap(r, sc.limits, why) == 2 * kMaxScale);  // none saturated
  r.circles[0].saturated = true;  // at 1 rad/s of the square's 2.7
  CHECK(saturatedCircleCap(r, sc.limits, why) == Approx(1.0 / sc.limits.w_max_rad_s));
  CHECK(why == "the in-place skidpad circle, which saturated");
  r.circles[1].saturated = true;  // v 0.2 of 0.3, ω 0.4 of 2.7: within them from 2/3
  CHECK(saturatedCircleCap(r, sc.limits, why) == Approx(1.0 / sc.limits.w_max_rad_s));
  const Feasibility none = findFeasibility(sc, 0.5 * kMinScale, "a circle that saturated");
  CHECK(none.max_scale == 0);
  CHECK(none.bound_by == "a circle that saturated");
}
