// The seam between the closed loop and what it drives (sim/closed_loop.h): a plant takes the four
// motors' torques at the wheel axles for one step and reports what the wheels, the body and the
// robot's half of the energy ledger did. The analytic model (sim/analytic_plant.h) and Bullet
// (physics/bullet_plant.h) each implement it; a new engine or contact law is one more.
// Plain types only: no engine's types cross it.
#pragma once

#include <array>

#include "analytic/kinematics.h"
#include "sim/run_result.h"

namespace amr {

// The base-link origin's velocity in the body's axes (+x forward, +y left) and its yaw rate.
struct Twist {
  double v_m_s = 0, v_lateral_m_s = 0, w_rad_s = 0;
};

class Plant {
 public:
  virtual ~Plant() = default;
  // Joint speed of wheel k [rad/s], + forward, at the start of the next step.
  virtual double wheelSpeed(int k) const = 0;
  // One step of the run's dt under each motor's torque at its wheel's axle [N·m] (before any
  // bearing drag the plant models itself).
  virtual void step(const std::array<double, kWheels>& motor_torque_Nm) = 0;
  virtual Pose2 pose() const = 0;  // planar pose of the base-link origin, in the floor's frame
  virtual Twist twist() const = 0;
  // The robot's half of the ledger (and any contact statistics) counts from here: after the
  // plant has settled, at the run's start.
  virtual void beginAccounting() = 0;
  // Writes the robot's half of the ledger since beginAccounting: kinetic and potential energy,
  // rolling, sliding, viscous and soft-contact work; and, for a contact plant, the per-wheel
  // contact statistics.
  virtual void report(BackendResult& r) const = 0;
};

}  // namespace amr
