#include "control/derived_gains.h"

#include <algorithm>

namespace amr {

double motorLoopInertia_kgm2(const AnalyticParams& a, DriveTopology drive) {
  const double R2 = a.R_m * a.R_m;
  // a.wheel_inertia_kgm2 holds the wheel's share of its motor's rotor (lumpedAnalytic,
  // config/run_config.h).
  return wheelsPerMotor(drive) *
         (std::min(a.m_kg * R2 / 4, a.Iz_kgm2 * R2 / (a.L_m * a.L_m)) + a.wheel_inertia_kgm2);
}

double mechanicalTimeConstant_s(const MotorParams& m, double J) {
  return J * m.Ra_ohm / (m.Kt_Nm_per_A() * m.Ke_V_s_per_rad);
}

ControllerGains derivedGains(const MotorParams& m, double J) {
  ControllerGains g;
  g.Kp_V_per_rad_s = kSpeedLoopBandwidthFactor * m.Ke_V_s_per_rad;
  g.Ki_V_per_rad = g.Kp_V_per_rad_s / mechanicalTimeConstant_s(m, J);
  return g;
}

}  // namespace amr
