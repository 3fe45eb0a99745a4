// The seam between the closed loop and what it drives (loop/closed_loop.h): a plant takes the four
// motors' torques at the wheel axles for one step and reports what the wheels, the body and the
// robot's half of the energy ledger did. The analytic model (loop/analytic_plant.h) and Bullet
// (physics/physics_backend.h) each implement it; a new engine or contact law is one more.
// Plain types only: no engine's types cross it.
#pragma once

#include <Eigen/Core>
#include <array>

#include "analytic/kinematics.h"
#include "results/run_result.h"

namespace amr {

// The base-link origin's velocity in the body's axes (+x forward, +y left) and its yaw rate.
struct Twist {
  double v_m_s = 0, v_lateral_m_s = 0, w_rad_s = 0;
};

// The base link's rigid state in three dimensions, in the floor's frame (x, y on the plane, z
// along its normal, as pose()): for what the planar pose and twist do not say (tilt, height).
struct BodyState {
  Eigen::Vector3d com_m = Eigen::Vector3d::Zero();     // [m] the base link's CoM
  Eigen::Vector3d v_m_s = Eigen::Vector3d::Zero();     // [m/s] its velocity
  Eigen::Matrix3d R_FB = Eigen::Matrix3d::Identity();  // the base link's axes in the floor's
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
  virtual BodyState body() const = 0;
  // The robot's half of the ledger (and any contact statistics) counts from here: after the
  // plant has settled, at the run's start.
  virtual void beginAccounting() = 0;
  // Writes the robot's half of the ledger since beginAccounting: kinetic and potential energy,
  // rolling, sliding, viscous and soft-contact work; and, for a contact plant, the per-wheel
  // contact statistics.
  virtual void report(BackendResult& r) const = 0;
};

}  // namespace amr
