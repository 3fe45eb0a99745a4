#include "loop/wheel_drive.h"

namespace amr {

WheelDrive::WheelDrive(const RunConfig& cfg)
    : cfg_(cfg),
      motor_(cfg.motor, cfg.dt_s),
      motors_per_side_(motorsPerSide(cfg.drive)),
      wheels_per_motor_(amr::wheelsPerMotor(cfg.drive)) {}

void WheelDrive::step(Plant& plant, const DriverLimits& driver, const SideSpeeds& target,
                      double tau_ff_left_Nm, double tau_ff_right_Nm) {
  const double dt = cfg_.dt_s;
  for (int k = 0; k < kWheels; ++k) wheels_[k].w_rad_s = plant.wheelSpeed(k);
  VoltageCommand side_command[2];
  for (int side = 0; side < 2; ++side) {
    const int front = side == 0 ? kFrontLeft : kFrontRight,
              rear = side == 0 ? kRearLeft : kRearRight;
    const double w_side = 0.5 * (wheels_[front].w_rad_s + wheels_[rear].w_rad_s);
    // The side's motors (one or two) share the side torque.
    side_command[side] = controllers_[side].update(
        motor_, driver, cfg_.gains, side == 0 ? target.left_rad_s : target.right_rad_s, w_side,
        (side == 0 ? tau_ff_left_Nm : tau_ff_right_Nm) / motors_per_side_, dt);
  }
  for (int k = 0; k < kWheels; ++k) {  // a side's front wheel first: its motor, if shared
    WheelStep& ws = wheels_[k];
    const WheelStep& front = wheels_[isLeft(k) ? kFrontLeft : kFrontRight];
    if (!carriesMotor(cfg_.drive, k)) {  // the side's one motor, filed under its front wheel
      ws.i0_A = front.i0_A;
      ws.command = front.command;
      ws.motor = front.motor;
    } else {
      ws.i0_A = current_[k];
      ws.command = side_command[isLeft(k) ? 0 : 1];
      // A rear motor with its front motor's speed and current (a plant that ties a side's
      // wheels, as the analytic one does) gives its front motor's step: computed once.
      if (&ws != &front && ws.w_rad_s == front.w_rad_s && ws.i0_A == front.i0_A)
        ws.motor = front.motor;
      else
        ws.motor = motor_.step(current_[k], ws.command.V, motorSpeed(cfg_.drive, wheels_, k));
      current_[k] = ws.motor.i_end_A;
    }
    motor_torque_[k] = ws.motor.torque_Nm / wheels_per_motor_;  // a chain splits it in two
  }
  plant.step(motor_torque_);
}

}  // namespace amr
