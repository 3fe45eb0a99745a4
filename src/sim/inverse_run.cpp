#include "sim/inverse_run.h"

#include <algorithm>
#include <cmath>

#include "analytic/kinematics.h"

namespace amr {

std::vector<double> gradient(const std::vector<double>& y, const std::vector<double>& x) {
  const size_t n = y.size();
  std::vector<double> g(n, 0.0);
  if (n < 2) return g;
  g[0] = (y[1] - y[0]) / (x[1] - x[0]);
  g[n - 1] = (y[n - 1] - y[n - 2]) / (x[n - 1] - x[n - 2]);
  for (size_t i = 1; i + 1 < n; ++i) {
    const double hl = x[i] - x[i - 1], hr = x[i + 1] - x[i];
    g[i] = (hl * hl * y[i + 1] - hr * hr * y[i - 1] + (hr * hr - hl * hl) * y[i]) / (hl * hr * (hl + hr));
  }
  return g;
}

SampledProfile sampleProfile(const Profile& profile, double dt) {
  SampledProfile s;
  ProfileCursor cursor(profile);
  const long n = std::lround(profile.duration() / dt);
  for (long k = 0; k <= n; ++k) {
    const Command c = cursor.at(static_cast<double>(k) * dt);
    s.t_s.push_back(static_cast<double>(k) * dt);
    s.v_m_s.push_back(c.v_m_s);
    s.w_rad_s.push_back(c.w_rad_s);
    s.dv_m_s2.push_back(c.dv_m_s2);
    s.dw_rad_s2.push_back(c.dw_rad_s2);
  }
  return s;
}

double trapezoidIntegral(const std::vector<double>& y, const std::vector<double>& x) {
  double s = 0;
  for (size_t i = 1; i < y.size(); ++i) s += 0.5 * (y[i] + y[i - 1]) * (x[i] - x[i - 1]);
  return s;
}

InverseOutput runInverse(const SampledProfile& prof, const AnalyticParams& p, const MotorParams& m,
                         const DriverLimits& d, double paper_Kt) {
  const auto& t = prof.t_s;
  const size_t n = t.size();
  const bool exact = prof.dv_m_s2.size() == n && prof.dw_rad_s2.size() == n;
  const std::vector<double> dv = exact ? prof.dv_m_s2 : gradient(prof.v_m_s, t);
  const std::vector<double> dw = exact ? prof.dw_rad_s2 : gradient(prof.w_rad_s, t);
  const AnalyticCoeffs coeffs = coefficients(p);
  InverseOutput out;
  out.rows.resize(n);
  std::vector<double> iL(n), iR(n);
  for (size_t k = 0; k < n; ++k) {
    InverseRow& r = out.rows[k];
    r.t_s = t[k];
    r.v_m_s = prof.v_m_s[k];
    r.w_rad_s = prof.w_rad_s[k];
    r.dv_m_s2 = dv[k];
    r.dw_rad_s2 = dw[k];
    r.dyn = inverseDynamics(coeffs, r.v_m_s, r.w_rad_s, r.dv_m_s2, r.dw_rad_s2);
    const SideSpeeds s = wheelSpeedsFor(r.v_m_s, r.w_rad_s, p.R_m, p.L_m);
    r.wheel_left_rad_s = s.left_rad_s;
    r.wheel_right_rad_s = s.right_rad_s;
    iL[k] = r.current_left_A = currentForTorque(m, 0.5 * r.dyn.tau_left_Nm, s.left_rad_s);
    iR[k] = r.current_right_A = currentForTorque(m, 0.5 * r.dyn.tau_right_Nm, s.right_rad_s);
  }
  const std::vector<double> diL = gradient(iL, t), diR = gradient(iR, t);
  std::vector<double> abs_tau(n), drawn(n);
  InverseTotals& T = out.totals;
  for (size_t k = 0; k < n; ++k) {
    InverseRow& r = out.rows[k];
    // (13): V = Ra·i + La·di/dt + Ke·ω
    r.voltage_left_V = m.Ra_ohm * iL[k] + m.La_H * diL[k] + m.Ke_V_s_per_rad * r.wheel_left_rad_s;
    r.voltage_right_V = m.Ra_ohm * iR[k] + m.La_H * diR[k] + m.Ke_V_s_per_rad * r.wheel_right_rad_s;
    r.bus_power_W = 2.0 * (r.voltage_left_V * iL[k] + r.voltage_right_V * iR[k]);
    abs_tau[k] = std::abs(r.dyn.tau_left_Nm) + std::abs(r.dyn.tau_right_Nm);
    drawn[k] = std::max(r.bus_power_W, 0.0);
    T.peak_motor_current_A = std::max({T.peak_motor_current_A, std::abs(iL[k]), std::abs(iR[k])});
    T.peak_motor_voltage_V =
        std::max({T.peak_motor_voltage_V, std::abs(r.voltage_left_V), std::abs(r.voltage_right_V)});
  }
  T.duration_s = n ? t.back() - t.front() : 0.0;
  T.paper_integrated_torque_Nms = trapezoidIntegral(abs_tau, t);
  T.paper_current_figure_As = T.paper_integrated_torque_Nms / paper_Kt;
  T.energy_Wh = trapezoidIntegral(drawn, t) / 3600.0;
  T.charge_Ah = T.energy_Wh / d.supply_V;
  T.within_supply = T.peak_motor_voltage_V <= d.supply_V;
  return out;
}

}  // namespace amr
