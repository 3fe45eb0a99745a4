// Wheel-speed controller, one per wheel, shared by every backend so that their difference is the
// plant alone: feed-forward voltage from the inverse model plus PI on the speed error, saturated
// by the driver, with conditional-integration anti-windup.
//   V = Ra·i_ff + Ke·ω*  +  Kp·e + Ki·∫e dt,   e = ω* − ω,   i_ff = current for τ_ff at ω*.
#pragma once

#include "motor/dc_motor.h"

namespace amr {

struct ControllerGains {
  double Kp_V_per_rad_s = 2.0;  // proportional: 2 V per rad/s of wheel-speed error
  double Ki_V_per_rad = 20.0;   // integral: Kp / 0.1 s
};

class WheelSpeedController {
 public:
  // target and measured wheel speeds [rad/s]; tau_ff [N·m] the feed-forward output torque.
  VoltageCommand update(const MotorIntegrator& motor, const DriverLimits& driver,
                        const ControllerGains& gains, double w_target, double w_measured,
                        double tau_ff, double dt);

 private:
  double integral_rad_ = 0;  // ∫e dt [rad]
};

}  // namespace amr
