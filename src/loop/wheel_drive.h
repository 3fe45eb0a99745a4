// The drive half of the closed loop, shared by every loop that drives a plant (the profile's run,
// loop/closed_loop.h, and the replay of a measured log, replay/replay.h): one wheel-speed
// controller a side, measuring the side's mean wheel speed and commanding its motors (12)-(13),
// the motors' torques into the plant for one step. What the targets are and where the
// feed-forward torques come from is the caller's.
#pragma once

#include <array>

#include "config/run_config.h"
#include "control/wheel_controller.h"
#include "loop/plant.h"
#include "motor/dc_motor.h"
#include "results/run_accumulator.h"

namespace amr {

class WheelDrive {
 public:
  explicit WheelDrive(const RunConfig& cfg);
  // One step of the run's dt: each side's controller tracks its target wheel speed [rad/s] with
  // the side's feed-forward torque tau_ff [N·m] (split over the side's motors), under `driver`;
  // the motors' torques step the plant.
  void step(Plant& plant, const DriverLimits& driver, const SideSpeeds& target,
            double tau_ff_left_Nm, double tau_ff_right_Nm);
  // Each wheel's step just taken: its speed, its motor's current, torque and voltage.
  const std::array<WheelStep, kWheels>& wheels() const { return wheels_; }
  double wheelsPerMotor() const { return wheels_per_motor_; }

 private:
  const RunConfig& cfg_;
  MotorIntegrator motor_;
  double motors_per_side_, wheels_per_motor_;
  // Four integrators, one a wheel, wind up against each other on Coulomb contact: in a corner the
  // front and rear wheels of a side carry different traction, and on the straight after it both
  // wheels stick to the floor at the same speed, so no speed error ever unwinds them (measured on
  // the rounded square: ±0.15-0.2 N·m held front against rear on every straight, +33 % charge on
  // the straights). Hence one a side.
  std::array<WheelSpeedController, 2> controllers_;  // left, right
  std::array<double, kWheels> current_{};            // [A] each motor's at the step start
  std::array<WheelStep, kWheels> wheels_;
  std::array<double, kWheels> motor_torque_{};  // [N·m] at each wheel's axle
};

}  // namespace amr
