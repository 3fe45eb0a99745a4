// The skidpad (run/skidpad.h) on the default robot under Coulomb's circle. In place the sides turn
// as if the track were (a²+b²)/b² times the geometric one; on an arc a translation adds no slip,
// so the ratio is the same at any radius but for the centripetal load m·v²/r, which takes friction
// from the turn on tight circles (the sides' ICRs move inwards: the ratio falls there).
#include <catch2/catch.hpp>
#include <cmath>

#include "maneuvers.h"
#include "run/skidpad.h"

using namespace amr;

namespace {
// In place: the closed form holds for equal loads and exact Coulomb friction; what is left is the
// soft contacts' front/rear load split (a fraction of a percent). Measured: 1e-4.
constexpr double kInPlaceTrack = 0.02;
// On wide circles (lateral acceleration v²/r below 1 % of μs·g) the centripetal load is negligible
// and the ratio is the in-place one; what is left is the speed loops' residual error against a
// side-speed difference of only ω·L_eff (17 mm/s at 5 m, 0.2 m/s). Measured: within 0.6 %.
constexpr double kWideCircleTrack = 0.01;
// Extended model against physics: the model's per-wheel solution carries the centripetal load
// quasi-steadily in its side slip and in its wheels' torques; what is left is the soft contacts'
// load split and the speed loops' residual (measured: track within 0.6 %, wheel power within
// 0.2 %; the wheel power within 1.4 % at r = 0.1 m while the torques came from the lumped model).
constexpr double kModelTrack = 0.02;
constexpr double kModelWheelPower = 0.02;
// The tightest circle's centripetal load takes only 8 % of the friction budget: the sides still
// slip most of the in-place excess over the geometric track, so at least half of it remains.
constexpr double kTightCircleKeepsOfExcess = 0.5;
}  // namespace

TEST_CASE("skidpad, in place: the effective-track ratio is (a²+b²)/b² for the default robot") {
  const RunConfig c = test::defaultRun();
  SkidpadOptions o;
  o.radii_m = {};
  const SkidpadResult r = runSkidpad(c, o);
  const double a = c.robot.halfWheelbase(), b = c.robot.track_m / 2;
  REQUIRE(r.circles.size() == 1);
  CHECK(r.circles[0].steady);
  CHECK(r.circles[0].measured.track_ratio ==
        Approx((a * a + b * b) / (b * b)).epsilon(kInPlaceTrack));
  CHECK(r.circles[0].measured.w_rad_s == Approx(o.in_place_yaw_rate_rad_s).epsilon(kInPlaceTrack));
}

TEST_CASE(
    "skidpad, circles: the ratio rises from the tightest circle to the in-place (a²+b²)/b², never "
    "toward 1") {
  const RunConfig c = test::defaultRun();
  SkidpadOptions o;
  o.radii_m = {0.1, 0.5, 5};
  const SkidpadResult r = runSkidpad(c, o);
  const double a = c.robot.halfWheelbase(), b = c.robot.track_m / 2,
               coulomb = (a * a + b * b) / (b * b);
  REQUIRE(r.circles.size() == 4);
  for (const SkidpadCircle& k : r.circles) {
    INFO("radius " << k.radius_m << " m: ratio " << k.measured.track_ratio << ", model "
                   << k.model.track_ratio);
    CHECK(k.steady);
    CHECK(k.measured.track_ratio == Approx(k.model.track_ratio).epsilon(kModelTrack));
    CHECK(k.measured.wheel_power_W == Approx(k.model.wheel_power_W).epsilon(kModelWheelPower));
    if (k.radius_m >= 0.5)
      CHECK(k.measured.track_ratio == Approx(coulomb).epsilon(kWideCircleTrack));
  }
  // The tightest circle: the centripetal load (8 % of μs·g at 0.1 m) lowers the ratio below both.
  CHECK(r.circles[1].measured.track_ratio < r.circles[2].measured.track_ratio);
  CHECK(r.circles[1].measured.track_ratio > 1.0 + kTightCircleKeepsOfExcess * (coulomb - 1.0));
}

TEST_CASE("skidpad's model says when it has no solution: a circle the floor cannot hold") {
  RunConfig c = test::defaultRun();
  CHECK(modelCircle(c, 0.2, 1.0).solved);
  // 2.5 m/s² of centripetal acceleration on a floor of μ 0.02 (0.2 m/s² at most): no friction
  // balances it, so no wheel speeds do.
  c.floor.lateral_friction = 0.02;
  CHECK_FALSE(modelCircle(c, 0.5, 5.0).solved);
}
