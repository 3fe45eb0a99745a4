#include "control/derived_gains.h"

#include <algorithm>
#include <cmath>

namespace amr {

double slippingLoopInertia_kgm2(const AnalyticParams& a, DriveTopology drive) {
  // a.wheel_inertia_kgm2 holds the wheel's share of its motor's rotor (lumpedAnalytic,
  // config/run_config.h).
  return wheelsPerMotor(drive) * a.wheel_inertia_kgm2;
}

double motorLoopInertia_kgm2(const AnalyticParams& a, DriveTopology drive) {
  const double R2 = a.R_m * a.R_m;
  return wheelsPerMotor(drive) * std::min(a.m_kg * R2 / 4, a.Iz_kgm2 * R2 / (a.L_m * a.L_m)) +
         slippingLoopInertia_kgm2(a, drive);
}

double mechanicalTimeConstant_s(const MotorParams& m, double J) {
  return J * m.Ra_ohm / (m.Kt_Nm_per_A() * m.Ke_V_s_per_rad);
}

double nyquistLoopGain(const MotorParams& m, const ControllerGains& g, double J, double dt) {
  const double a = std::exp(-dt / mechanicalTimeConstant_s(m, J));
  return (g.Kp_V_per_rad_s + 0.5 * g.Ki_V_per_rad * dt) * (1 - a) / (m.Ke_V_s_per_rad * (1 + a));
}

ControllerGains derivedGains(const MotorParams& m, double J_stick, double J_slip, double dt) {
  const double tau_i = mechanicalTimeConstant_s(m, J_stick);  // Kp/Ki: the PI's zero
  ControllerGains g;
  g.Kp_V_per_rad_s = kSpeedLoopBandwidthFactor * m.Ke_V_s_per_rad;
  g.Ki_V_per_rad = g.Kp_V_per_rad_s / tau_i;
  // |L(−1)| is proportional to Kp at a fixed zero: scale both to the margin.
  const double over = nyquistLoopGain(m, g, J_slip, dt) * kMinSpeedLoopGainMargin;
  if (over > 1) {
    g.Kp_V_per_rad_s /= over;
    g.Ki_V_per_rad /= over;
  }
  return g;
}

}  // namespace amr
