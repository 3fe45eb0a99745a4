#include <catch2/catch.hpp>
#include <cmath>

#include "trajectory/commanded_path.h"
#include "trajectory/route.h"

using namespace amr;

namespace {
Route square(Strategy s) {
  Route r;
  r.strategy = s;
  r.corner_radius_m = 0.111;
  r.waypoints_m = {{0, 0}, {1, 0}, {1, 1}, {0, 1}, {0, 0}};
  return r;
}
// Midpoint integration of (1)-(3) at 0.1 ms along an exact piecewise profile: local error O(dt³),
// and the profile's own corner geometry is integrated by Simpson to ~1e-12 m.
constexpr double kClosure_m = 1e-6;
// The heading is the profile's ω integrated piece by piece in closed form: rounding of a few
// dozen pieces, far below 1e-9 rad.
constexpr double kHeadingClosure_rad = 1e-9;
// A profile sample counts as stopped at |v| below rounding, and as turning above 0.1 rad/s (the
// corners turn at up to ω_max = 2.7 rad/s; the ramps' ends are excluded by this).
constexpr double kStopped_m_s = 1e-12;
constexpr double kTurning_rad_s = 0.1;
// A smooth corner never stops: away from the start and end ramps the speed stays above 0.1 m/s
// (the corners pass at min(v_max, r·ω_max) = 0.3 m/s on the default limits).
constexpr double kNeverStops_m_s = 0.1;
// The profile's pieces reach each limit exactly, to rounding.
constexpr double kLimitRounding = 1e-12;
}  // namespace

TEST_CASE("a closed square returns to its start, sharp and smooth") {
  for (Strategy s : {Strategy::Sharp, Strategy::Smooth}) {
    const Profile p = buildProfile(square(s), MotionLimits{});
    const Pose2 end = integrateCommand(p, {0, 0, 0}, 1e-4);
    INFO(strategyName(s));
    CHECK(std::hypot(end.x_m, end.y_m) < kClosure_m);
    CHECK(std::remainder(end.theta_rad - 3 * M_PI / 2, 2 * M_PI) ==
          Approx(0).margin(kHeadingClosure_rad));
  }
}

TEST_CASE("sharp corners stop, smooth corners never do and respect every limit") {
  const MotionLimits lim;
  const Profile sharp = buildProfile(square(Strategy::Sharp), lim);
  const Profile smooth = buildProfile(square(Strategy::Smooth), lim);
  CHECK(smooth.duration() < sharp.duration());
  bool sharp_stopped = false;
  for (double t = 0.01; t < sharp.duration() - 0.01; t += 0.001) {
    const Command c = sharp.sample(t);
    if (std::abs(c.v_m_s) < kStopped_m_s && std::abs(c.w_rad_s) > kTurning_rad_s)
      sharp_stopped = true;
  }
  CHECK(sharp_stopped);
  for (double t = 0.5; t < smooth.duration() - 0.7; t += 0.001) {
    const Command c = smooth.sample(t);
    CHECK(c.v_m_s > kNeverStops_m_s);
    CHECK(c.v_m_s <= lim.v_max_m_s + kLimitRounding);
    CHECK(std::abs(c.w_rad_s) <= lim.w_max_rad_s + kLimitRounding);
    CHECK(std::abs(c.dw_rad_s2) <= lim.alpha_max_rad_s2 + kLimitRounding);
  }
}

TEST_CASE("a smooth corner whose ramps are instant is a circular arc: tangent length = r") {
  MotionLimits lim;
  lim.alpha_max_rad_s2 = 1e9;
  Route r;
  r.strategy = Strategy::Smooth;
  r.corner_radius_m = 0.2;
  r.waypoints_m = {{0, 0}, {1, 0}, {1, 1}};
  const Profile p = buildProfile(r, lim);
  // Two straights of 1 − 0.2 m at 0.3 m/s (with the start/end ramps) plus a quarter arc.
  const Pose2 end = integrateCommand(p, {0, 0, 0}, 1e-4);
  CHECK(end.x_m == Approx(1.0).margin(kClosure_m));
  CHECK(end.y_m == Approx(1.0).margin(kClosure_m));
}

TEST_CASE("routes the limits cannot drive are refused with a reason") {
  Route r = square(Strategy::Smooth);
  r.corner_radius_m = 0.6;  // tangent 0.6 m per corner on 1 m legs
  CHECK_THROWS_AS(buildProfile(r, MotionLimits{}), RouteError);
  r.waypoints_m = {{0, 0}, {1, 0}, {0, 0.01}};  // almost a U-turn
  r.corner_radius_m = 0.1;
  CHECK_THROWS_AS(buildProfile(r, MotionLimits{}), RouteError);
  r.waypoints_m = {{0, 0}, {0, 0}};
  CHECK_THROWS_AS(buildProfile(r, MotionLimits{}), RouteError);
}
