// The pose tracker (Kanayama et al., 1990) on poses worked by hand. Gains k_x = 2 1/s, k_y = 4
// 1/m², k_θ = 3 1/m and deadbands 0.25 m and 0.125 rad keep the arithmetic to binary fractions;
// the reference command is v_ref = 0.5 m/s, ω_ref = 0.25 rad/s.
//   v = v_ref·cos e_θ + k_x·e_x,   ω = ω_ref + v_ref·(k_y·e_y + k_θ·sin e_θ)
#include <catch2/catch.hpp>
#include <cmath>

#include "control/pose_tracker.h"

using namespace amr;

namespace {
// Where a cosine or sine, or a decimal millimetre, enters, the result carries a few ulps of
// rounding; 1e-12 m/s or rad/s is a million times that and a billion times below any gain's effect
// here.
constexpr double kRounding = 1e-12;

PoseTrackingGains roundGains() {
  PoseTrackingGains k;
  k.k_x_per_s = 2.0;
  k.k_y_per_m2 = 4.0;
  k.k_theta_per_m = 3.0;
  k.deadband_m = 0.25;
  k.deadband_rad = 0.125;
  return k;
}

Command ref() {
  Command c;
  c.v_m_s = 0.5;
  c.w_rad_s = 0.25;
  c.dv_m_s2 = 0.75;  // the feed-forward accelerations pass through untouched
  c.dw_rad_s2 = -1.0;
  return c;
}
}  // namespace

TEST_CASE("deadband: zero inside the band, the excess outside it, with the error's sign") {
  CHECK(deadband(0.2, 0.25) == 0.0);
  CHECK(deadband(-0.25, 0.25) == 0.0);
  CHECK(deadband(1.25, 0.25) == 1.0);
  CHECK(deadband(-1.25, 0.25) == -1.0);
}

TEST_CASE("pose tracker: on the reference pose the command is the reference") {
  const Pose2 p{1.0, 2.0, 0.5};
  const Command c = trackPose(ref(), p, p, roundGains());
  CHECK(c.v_m_s == 0.5);
  CHECK(c.w_rad_s == 0.25);
  CHECK(c.dv_m_s2 == 0.75);
  CHECK(c.dw_rad_s2 == -1.0);
}

TEST_CASE("pose tracker: 1.25 m behind the reference speeds up by k_x·(1.25 − 0.25)") {
  // Robot at the origin facing +x, reference 1.25 m ahead: e_x = 1.25 − 0.25 (band) = 1 m.
  const Command c = trackPose(ref(), {1.25, 0.0, 0.0}, {0.0, 0.0, 0.0}, roundGains());
  CHECK(c.v_m_s == 0.5 + 2.0 * 1.0);
  CHECK(c.w_rad_s == 0.25);
  // The error is taken in the robot's frame: facing +y, the reference 1.25 m along +y is the same
  // along-track error, not a cross-track one.
  const Command up = trackPose(ref(), {0.0, 1.25, M_PI / 2}, {0.0, 0.0, M_PI / 2}, roundGains());
  CHECK(up.v_m_s == Approx(2.5).margin(kRounding));
  CHECK(up.w_rad_s == Approx(0.25).margin(kRounding));
}

TEST_CASE("pose tracker: 1.25 m to the right of the reference turns left by v_ref·k_y·1") {
  // Reference 1.25 m to the robot's left (+y while facing +x): e_y = 1 m after the band,
  // ω = 0.25 + 0.5·4·1 = 2.25 rad/s; the speed is the reference's.
  const Command c = trackPose(ref(), {0.0, 1.25, 0.0}, {0.0, 0.0, 0.0}, roundGains());
  CHECK(c.v_m_s == 0.5);
  CHECK(c.w_rad_s == 2.25);
}

TEST_CASE("pose tracker: a heading error of π/6 beyond the band, by cos and sin of π/6") {
  const Command c = trackPose(ref(), {0.0, 0.0, M_PI / 6 + 0.125}, {0.0, 0.0, 0.0}, roundGains());
  CHECK(c.v_m_s == Approx(0.5 * std::sqrt(3.0) / 2).margin(kRounding));  // 0.5·cos 30°
  CHECK(c.w_rad_s == Approx(0.25 + 0.5 * 3.0 * 0.5).margin(kRounding));  // 0.25 + 0.5·3·sin 30°
}

TEST_CASE("pose tracker: the heading error wraps, so it turns the short way across ±π") {
  // Robot at π − 0.25, reference at −π + 0.25: 0.5 rad to the left, not 2π − 0.5 to the right;
  // e_θ = 0.5 − 0.125 = 0.375 rad.
  const Command c =
      trackPose(ref(), {0.0, 0.0, -M_PI + 0.25}, {0.0, 0.0, M_PI - 0.25}, roundGains());
  CHECK(c.v_m_s == Approx(0.5 * std::cos(0.375)).margin(kRounding));
  CHECK(c.w_rad_s == Approx(0.25 + 0.5 * 3.0 * std::sin(0.375)).margin(kRounding));
  CHECK(c.w_rad_s > ref().w_rad_s);
}

TEST_CASE("pose tracker at rest: no yaw correction, since Kanayama scales it by v_ref") {
  Command still = ref();
  still.v_m_s = 0.0;
  const Command c = trackPose(still, {1.25, 1.25, 1.0}, {0.0, 0.0, 0.0}, roundGains());
  CHECK(c.w_rad_s == 0.25);
  CHECK(c.v_m_s == 2.0 * 1.0);  // the along-track term still acts: e_x = 1.25 − 0.25
}

TEST_CASE("pose tracker defaults: millimetre errors inside the 5 mm / 0.01 rad band are ignored") {
  const PoseTrackingGains k;  // the defaults the scenarios use
  REQUIRE(k.deadband_m == 0.005);
  REQUIRE(k.deadband_rad == 0.01);
  const Command inside = trackPose(ref(), {0.004, -0.004, 0.009}, {0.0, 0.0, 0.0}, k);
  CHECK(inside.v_m_s == ref().v_m_s);
  CHECK(inside.w_rad_s == ref().w_rad_s);
  // 7 mm ahead: 2 mm past the band, v = 0.5 + 3·0.002 = 0.506 m/s.
  const Command ahead = trackPose(ref(), {0.007, 0.0, 0.0}, {0.0, 0.0, 0.0}, k);
  CHECK(ahead.v_m_s == Approx(0.5 + k.k_x_per_s * 0.002).margin(kRounding));
  CHECK(ahead.w_rad_s == ref().w_rad_s);
}
