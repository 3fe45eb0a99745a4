#include "motor/dc_motor.h"

#include <algorithm>
#include <cmath>

namespace amr {

TorqueLaw::TorqueLaw(const MotorParams& p)
    : k_drive_(p.efficiency * p.Ke_V_s_per_rad),
      k_regen_(p.Ke_V_s_per_rad / p.efficiency),
      tau_f_(p.friction_torque_Nm),
      inv_eps_(1.0 / p.friction_speed_eps_rad_s) {}

double TorqueLaw::frictionSign(double w) const { return std::clamp(w * inv_eps_, -1.0, 1.0); }

double TorqueLaw::torque(double i, double w) const {
  return ((i * w >= 0) ? k_drive_ : k_regen_) * i - tau_f_ * frictionSign(w);
}

double TorqueLaw::current(double torque, double w) const {
  const double electromagnetic = torque + tau_f_ * frictionSign(w);
  return electromagnetic / ((electromagnetic * w >= 0) ? k_drive_ : k_regen_);
}

MotorIntegrator::MotorIntegrator(const MotorParams& p, double dt) : p_(p), law_(p), dt_(dt) {
  if (p.La_H > 0) {
    const double tau_e = p.La_H / p.Ra_ohm;
    decay_ = std::exp(-dt / tau_e);
    f1_ = tau_e / dt * (1.0 - decay_);
    f2_ = tau_e / (2.0 * dt) * (1.0 - decay_ * decay_);
  } else {  // La = 0: the current follows the voltage at once
    decay_ = f1_ = f2_ = 0.0;
  }
}

MotorIntegrator::Step MotorIntegrator::step(double i0, double V, double w) const {
  const double i_ss = (V - p_.Ke_V_s_per_rad * w) / p_.Ra_ohm;
  const double d0 = i0 - i_ss;
  Step s;
  s.i_end_A = i_ss + d0 * decay_;
  s.i_mean_A = i_ss + d0 * f1_;
  s.i2_mean_A2 = i_ss * i_ss + 2.0 * i_ss * d0 * f1_ + d0 * d0 * f2_;
  s.torque_Nm = law_.torque(s.i_mean_A, w);
  return s;
}

VoltageCommand limitVoltage(const MotorParams& p, const DriverLimits& d, double V_req, double w) {
  VoltageCommand c;
  const double emf = p.Ke_V_s_per_rad * w;
  const double lo_i = emf - p.Ra_ohm * d.current_limit_A, hi_i = emf + p.Ra_ohm * d.current_limit_A;
  double V = V_req;
  if (V > hi_i || V < lo_i) {
    V = std::clamp(V, lo_i, hi_i);
    c.current_limited = true;
  }
  if (std::abs(V) > d.supply_V) {
    V = std::clamp(V, -d.supply_V, d.supply_V);
    c.voltage_saturated = true;
  }
  c.V = V;
  return c;
}

}  // namespace amr
