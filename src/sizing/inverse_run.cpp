#include "sizing/inverse_run.h"

#include <algorithm>
#include <cmath>

#include "analytic/kinematics.h"

namespace amr {

InverseStream::InverseStream(const AnalyticParams& p, const MotorParams& m, const DriverLimits& d,
                             DriveTopology drive, double paper_Kt, InverseRowSink sink)
    : p_(p),
      coeffs_(coefficients(p)),
      m_(m),
      d_(d),
      motors_per_side_(motorsPerSide(drive)),
      paper_Kt_(paper_Kt),
      sink_(std::move(sink)) {
  T_.drive = drive;
}

void InverseStream::add(double t, double v, double w, double dv, double dw) {
  InverseRow r{};
  r.t_s = t;
  r.v_m_s = v;
  r.w_rad_s = w;
  r.dv_m_s2 = dv;
  r.dw_rad_s2 = dw;
  withCurrents(r);
}

void InverseStream::addSampled(double t, double v, double w) {
  GradientWindow<2>::Values g;
  if (dvw_.push(t, {v, w}, g)) {
    sampled_.dv_m_s2 = g[0];
    sampled_.dw_rad_s2 = g[1];
    withCurrents(sampled_);
  }
  sampled_ = InverseRow{};
  sampled_.t_s = t;
  sampled_.v_m_s = v;
  sampled_.w_rad_s = w;
}

void InverseStream::withCurrents(InverseRow r) {
  r.dyn = inverseDynamics(coeffs_, r.v_m_s, r.w_rad_s, r.dv_m_s2, r.dw_rad_s2);
  const SideSpeeds s = wheelSpeedsFor(r.v_m_s, r.w_rad_s, p_.R_m, p_.L_m);
  r.wheel_left_rad_s = s.left_rad_s;
  r.wheel_right_rad_s = s.right_rad_s;
  // The side's motors share its torque, each at the side's wheel speed: the kinematics (4)-(5)
  // turn both wheels of a side alike.
  r.current_left_A = currentForTorque(m_, r.dyn.tau_left_Nm / motors_per_side_, s.left_rad_s);
  r.current_right_A = currentForTorque(m_, r.dyn.tau_right_Nm / motors_per_side_, s.right_rad_s);
  GradientWindow<2>::Values di;
  if (di_.push(r.t_s, {r.current_left_A, r.current_right_A}, di)) emit(pending_, di);
  pending_ = r;
}

void InverseStream::emit(InverseRow& r, const GradientWindow<2>::Values& di) {
  const double iL = r.current_left_A, iR = r.current_right_A;
  // (13): V = Ra·i + La·di/dt + Ke·ω
  r.voltage_left_V = m_.Ra_ohm * iL + m_.La_H * di[0] + m_.Ke_V_s_per_rad * r.wheel_left_rad_s;
  r.voltage_right_V = m_.Ra_ohm * iR + m_.La_H * di[1] + m_.Ke_V_s_per_rad * r.wheel_right_rad_s;
  r.bus_power_W = motors_per_side_ * (r.voltage_left_V * iL + r.voltage_right_V * iR);
  const double abs_tau = std::abs(r.dyn.tau_left_Nm) + std::abs(r.dyn.tau_right_Nm);
  const double drawn = std::max(r.bus_power_W, 0.0);
  T_.peak_motor_current_A = std::max({T_.peak_motor_current_A, std::abs(iL), std::abs(iR)});
  T_.peak_motor_voltage_V =
      std::max({T_.peak_motor_voltage_V, std::abs(r.voltage_left_V), std::abs(r.voltage_right_V)});
  if (rows_ == 0) {
    t_first_ = r.t_s;
  } else {  // the trapezoid rule, interval by interval
    T_.paper_integrated_torque_Nms += 0.5 * (abs_tau + prev_abs_tau_Nm_) * (r.t_s - t_last_);
    drawn_J_ += 0.5 * (drawn + prev_drawn_W_) * (r.t_s - t_last_);
  }
  t_last_ = r.t_s;
  prev_abs_tau_Nm_ = abs_tau;
  prev_drawn_W_ = drawn;
  ++rows_;
  if (sink_) sink_(r);
}

InverseTotals InverseStream::finish() {
  if (dvw_.count() > 0) {
    const GradientWindow<2>::Values g = dvw_.last();
    sampled_.dv_m_s2 = g[0];
    sampled_.dw_rad_s2 = g[1];
    withCurrents(sampled_);
  }
  if (di_.count() > 0) emit(pending_, di_.last());
  InverseTotals T = T_;
  T.duration_s = rows_ ? t_last_ - t_first_ : 0.0;
  T.paper_current_figure_As = T.paper_integrated_torque_Nms / paper_Kt_;
  T.energy_Wh = drawn_J_ / 3600.0;
  T.charge_Ah = T.energy_Wh / d_.supply_V;
  T.within_supply = T.peak_motor_voltage_V <= d_.supply_V;
  T.within_current_limit = T.peak_motor_current_A <= d_.current_limit_A;
  T.supply_V = d_.supply_V;
  T.current_limit_A = d_.current_limit_A;
  return T;
}

InverseTotals runInverse(const SampledProfile& prof, const AnalyticParams& p, const MotorParams& m,
                         const DriverLimits& d, DriveTopology drive, double paper_Kt,
                         const InverseRowSink& sink) {
  InverseStream block(p, m, d, drive, paper_Kt, sink);
  const size_t n = prof.t_s.size();
  const bool exact = prof.dv_m_s2.size() == n && prof.dw_rad_s2.size() == n;
  for (size_t k = 0; k < n; ++k) {
    if (exact)
      block.add(prof.t_s[k], prof.v_m_s[k], prof.w_rad_s[k], prof.dv_m_s2[k], prof.dw_rad_s2[k]);
    else
      block.addSampled(prof.t_s[k], prof.v_m_s[k], prof.w_rad_s[k]);
  }
  return block.finish();
}

InverseTotals inverseOfProfile(const Profile& profile, double dt, const AnalyticParams& p,
                               const MotorParams& m, const DriverLimits& d, DriveTopology drive,
                               double paper_Kt) {
  InverseStream block(p, m, d, drive, paper_Kt);
  ProfileCursor cursor(profile);
  const long n = std::lround(profile.duration() / dt);
  for (long k = 0; k <= n; ++k) {
    const double t = static_cast<double>(k) * dt;
    const Command c = cursor.at(t);
    block.add(t, c.v_m_s, c.w_rad_s, c.dv_m_s2, c.dw_rad_s2);
  }
  return block.finish();
}

}  // namespace amr
