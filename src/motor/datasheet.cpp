#include "motor/datasheet.h"

#include <cmath>
#include <sstream>

namespace amr {
namespace {
DerivationCheck compare(const std::string& what, double sheet, double model) {
  DerivationCheck c{what, sheet, model, (model - sheet) / sheet, false};
  c.contradicts = std::abs(c.relative_error) > kDatasheetConsistency;
  return c;
}
}  // namespace

MotorDerivation deriveMotor(const MotorDatasheet& d) {
  MotorDerivation out;
  MotorParams& p = out.params;
  const double V = d.nominal_voltage_V, I0 = d.no_load_current_A, Is = d.stall_current_A;
  p.Ra_ohm = V / Is;
  p.Ke_V_s_per_rad = (V - I0 * p.Ra_ohm) / d.no_load_speed_rad_s;
  const double Kt = d.stall_torque_Nm / (Is - I0);
  p.efficiency = Kt / p.Ke_V_s_per_rad;
  p.friction_torque_Nm = Kt * I0;
  p.La_H = d.assumed_inductance_H;
  p.rotor_inertia_kgm2 = d.gear_ratio * d.gear_ratio * d.assumed_rotor_inertia_kgm2;

  out.notes = {"Ra = V / I_stall",
               "Ke = (V - I0*Ra) / w0",
               "Kt = tau_stall / (I_stall - I0)",
               "eta = Kt / Ke (gearbox efficiency)",
               "tau_f = Kt * I0 (no-load friction)",
               "J_out = ratio^2 * J_rotor (assumed rotor inertia)",
               "L_a assumed: electrical time constant La/Ra"};

  if (p.efficiency > 1.0)
    out.checks.push_back(compare("gearbox efficiency Kt/Ke (must be <= 1)", 1.0, p.efficiency));
  if (d.max_efficiency) {
    const OperatingPoint& m = *d.max_efficiency;
    // On the two-point line: at current i, τ = Kt(i − I0) and ω = (V − Ra·i)/Ke.
    out.checks.push_back(compare("torque at the max-efficiency current [N*m]", m.torque_Nm,
                                 Kt * (m.current_A - I0)));
    out.checks.push_back(compare("speed at the max-efficiency current [rad/s]", m.speed_rad_s,
                                 (V - p.Ra_ohm * m.current_A) / p.Ke_V_s_per_rad));
  }
  if (d.max_output_power_W) {
    // P(i) = Kt(i − I0)(V − Ra·i)/Ke is largest at i* = (V/Ra + I0)/2.
    const double i_star = 0.5 * (V / p.Ra_ohm + I0);
    out.checks.push_back(compare("maximum output power [W]", *d.max_output_power_W,
                                 Kt * (i_star - I0) * (V - p.Ra_ohm * i_star) / p.Ke_V_s_per_rad));
  }
  if (d.quoted_torque_constant_Nm_per_A)
    out.checks.push_back(
        compare("quoted torque constant [N*m/A]", *d.quoted_torque_constant_Nm_per_A, Kt));
  return out;
}

}  // namespace amr
