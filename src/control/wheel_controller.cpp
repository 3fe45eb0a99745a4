#include "control/wheel_controller.h"

namespace amr {

VoltageCommand WheelSpeedController::update(const MotorIntegrator& motor, const DriverLimits& d,
                                            const ControllerGains& g, double w_target,
                                            double w_meas, double tau_ff, double dt) {
  const MotorParams& m = motor.params();
  const double V_ff =
      m.Ra_ohm * motor.law().current(tau_ff, w_target) + m.Ke_V_s_per_rad * w_target;
  const double e = w_target - w_meas;
  const double candidate = integral_rad_ + e * dt;
  const double V_req = V_ff + g.Kp_V_per_rad_s * e + g.Ki_V_per_rad * candidate;
  VoltageCommand c = limitVoltage(m, d, V_req, w_meas);
  // Anti-windup: while the output is limited, integrate only errors that pull it back inside.
  const bool limited = c.voltage_saturated || c.current_limited;
  if (!limited || (V_req - c.V) * e < 0) integral_rad_ = candidate;
  return c;
}

}  // namespace amr
