// The derived speed-loop gains (control/derived_gains.h) keep their stated gain margin on a
// slipping wheel. The truth is the sampled loop itself, simulated step by step: the plant
// ω' = (V/Ke − ω)/τm held over each step exactly (ω ← a·ω + (1 − a)·V/Ke, a = exp(−dt/τm)), the
// PI on the error: a loop gain scaled by less than the margin settles, by more it grows.
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>

#include "control/derived_gains.h"
#include "unit_motor.h"

using namespace amr;

namespace {
using amr::test::unitMotor;

// The speed error's size over the last 100 of 2000 steps after a 1 rad/s target step, the loop's
// gains times k.
double lateError(const MotorParams& m, const ControllerGains& g, double k, double J, double dt) {
  const double a = std::exp(-dt / mechanicalTimeConstant_s(m, J));
  double w = 0, integral = 0, late = 0;
  for (int step = 0; step < 2000; ++step) {
    const double e = 1.0 - w;
    integral += e * dt;
    const double V = k * (g.Kp_V_per_rad_s * e + g.Ki_V_per_rad * integral);
    w = a * w + (1 - a) * V / m.Ke_V_s_per_rad;
    if (step >= 1900) late = std::max(late, std::abs(e));
  }
  return late;
}
}  // namespace

TEST_CASE("derived gains: a wheel light enough to breach the margin gets a lower Kp, 6 dB kept",
          "[control]") {
  const MotorParams m = unitMotor();
  const double dt = 1e-3, J_stick = 0.01, J_slip = 0.001;  // τm 10 ms sticking, 1 ms slipping
  const ControllerGains g = derivedGains(m, J_stick, J_slip, dt);
  // n·Ke = 4 would give |L(−1)| ≈ 1.85 slipping: unstable; lowered to the margin.
  CHECK(g.Kp_V_per_rad_s < kSpeedLoopBandwidthFactor * m.Ke_V_s_per_rad);
  CHECK(g.Kp_V_per_rad_s / g.Ki_V_per_rad == Approx(mechanicalTimeConstant_s(m, J_stick)));
  // Settles at 0.9 of the margin, grows at 1.1 of it; settles sticking at the full margin.
  CHECK(lateError(m, g, 0.9 * kMinSpeedLoopGainMargin, J_slip, dt) < 1e-6);
  CHECK(lateError(m, g, 1.1 * kMinSpeedLoopGainMargin, J_slip, dt) > 1.0);
  CHECK(lateError(m, g, 1.0, J_stick, dt) < 1e-6);
}

TEST_CASE("derived gains: n·Ke where the margin holds (the heavy robot's 48 V maxon)",
          "[control]") {
  MotorParams m;  // tests/data/heavy_pivot_square.yaml's motor at the output shaft
  m.Ra_ohm = 1.1594;
  m.Ke_V_s_per_rad = 3.1955;
  m.efficiency = 0.7526;
  m.friction_torque_Nm = 0.0;
  const double dt = 1e-3, J_stick = 0.4142, J_slip = 0.07389;
  const ControllerGains g = derivedGains(m, J_stick, J_slip, dt);
  CHECK(g.Kp_V_per_rad_s == Approx(kSpeedLoopBandwidthFactor * m.Ke_V_s_per_rad));
  // 14.9 dB slipping (docs/control.md): a gain 5 x the design settles, 6 x grows.
  CHECK(1 / nyquistLoopGain(m, g, J_slip, dt) == Approx(5.53).epsilon(0.01));
  CHECK(lateError(m, g, 5.0, J_slip, dt) < 1e-6);
  CHECK(lateError(m, g, 6.0, J_slip, dt) > 1.0);
}
