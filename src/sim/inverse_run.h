// What the paper's Simulink block does: a sampled commanded profile (t, v, ω) through the inverse
// dynamics (16)-(21) into side torques, then through the motor model into currents and voltages.
// Derivatives of sampled signals follow numpy.gradient: second-order central differences on a
// non-uniform grid inside, first-order one-sided at the two ends. Integrals use the trapezoid rule.
#pragma once

#include <vector>

#include "analytic/dynamics.h"
#include "trajectory/profile.h"
#include "motor/dc_motor.h"

namespace amr {

struct SampledProfile {
  std::vector<double> t_s, v_m_s, w_rad_s;  // strictly increasing t
  std::vector<double> dv_m_s2, dw_rad_s2;   // exact derivatives if known; else numpy.gradient
};

// A piecewise profile sampled every dt, with its exact derivatives.
SampledProfile sampleProfile(const Profile& profile, double dt_s);

struct InverseRow {
  double t_s, v_m_s, w_rad_s, dv_m_s2, dw_rad_s2;
  InverseResult dyn;                       // (16)-(21); tau_left/right are side totals
  double wheel_left_rad_s, wheel_right_rad_s;
  double current_left_A, current_right_A;  // per motor (two motors a side)
  double voltage_left_V, voltage_right_V;  // per motor, eq (13) with La·di/dt
  double bus_power_W;                      // Σ V·i over the four motors
};

struct InverseTotals {
  double duration_s = 0;
  double paper_integrated_torque_Nms = 0;  // ∫(|τl| + |τr|) dt
  double paper_current_figure_As = 0;      // ÷ the paper's torque constant
  double charge_Ah = 0, energy_Wh = 0;     // drawn from the battery (positive bus power)
  double peak_motor_current_A = 0, peak_motor_voltage_V = 0;
  bool within_supply = true;               // |V| <= supply everywhere
};

struct InverseOutput {
  std::vector<InverseRow> rows;
  InverseTotals totals;
};

// numpy.gradient(y, x) with edge_order=1.
std::vector<double> gradient(const std::vector<double>& y, const std::vector<double>& x);
double trapezoidIntegral(const std::vector<double>& y, const std::vector<double>& x);

InverseOutput runInverse(const SampledProfile& profile, const AnalyticParams& p,
                         const MotorParams& motor, const DriverLimits& driver,
                         double paper_torque_constant_Nm_per_A);

}  // namespace amr
