// The robot's URDF as a floating-base btMultiBody on a floor, in a btMultiBodyDynamicsWorld.
// The only code (with the solver and the backend) that includes Bullet.
//
// Choices, each guarding a trap of Bullet 3.24's multibody path:
//  - linear and angular damping zero (the default 0.04 added ~23 % to straight-line torque);
//  - joint-speed clamp raised from 100 rad/s to 1000 rad/s;
//  - wheel friction rows aligned with the wheel and solved under the contact law
//  (WheelAlignedSolver);
//  - soft wheel contacts (PhysicsSettings), contact processing threshold 0 (no speculative points);
//  - inertias passed explicitly from the URDF; the base is placed at its CoM, in its principal
//    axes (a full inertia tensor rotates Bullet's base frame against the base link's);
//  - mesh collisions as convex hulls (btConvexHullShape of the mesh's vertices);
//  - a per-side drive (model/drive_topology.h) as a btMultiBodyGearConstraint of ratio −1 between
//    a side's front and rear wheel joints (q̇_front − q̇_rear = 0, a chain that neither slips nor
//    stretches), solved by WheelAlignedSolver with the contacts.
// A sloped floor (FloorParams::grade_rad) tilts the ground plane, gravity staying vertical; poses,
// yaw rate and the start pose are in the floor's frame (x, y on the plane, z along its normal).
#pragma once

#include <BulletCollision/BroadphaseCollision/btDbvtBroadphase.h>
#include <BulletCollision/CollisionDispatch/btDefaultCollisionConfiguration.h>
#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>
#include <BulletDynamics/Featherstone/btMultiBodyGearConstraint.h>
#include <BulletDynamics/Featherstone/btMultiBodyLinkCollider.h>

#include <array>
#include <memory>
#include <vector>

#include "analytic/kinematics.h"
#include "config/physics_settings.h"
#include "model/drive_topology.h"
#include "model/floor.h"
#include "model/robot_model.h"
#include "physics/wheel_aligned_solver.h"

namespace amr {

struct RigidState {
  btVector3 com_W, v_W, omega_W;  // base CoM position, velocity, angular velocity (world)
  btMatrix3x3 R_WB;               // base link orientation
};

class BulletRobot {
 public:
  // rotor_inertia_kgm2: each motor's rotor inertia reflected to its output shaft, added to the
  // spin inertia of the wheels it drives (the rotor turns with them through the gearbox): whole
  // to its wheel, or per side half to each of the two wheels the chain holds at one speed, which
  // reflects the one rotor once.
  BulletRobot(const RobotModel& robot, const FloorParams& floor, const PhysicsSettings& s,
              double gravity_m_s2, double dt_s, const Pose2& start, double rotor_inertia_kgm2,
              DriveTopology drive = DriveTopology::PerWheel);
  ~BulletRobot();
  BulletRobot(const BulletRobot&) = delete;
  BulletRobot& operator=(const BulletRobot&) = delete;

  // Torques [N·m] on the four wheel joints for the next step (Bullet clears them every step).
  void step(const std::array<double, kWheels>& joint_torque_Nm);

  double wheelSpeed(int k) const;  // joint speed [rad/s], + forward
  Pose2 pose() const;              // planar pose of the base link origin, in the floor's frame
  double forwardSpeed() const;     // base-link-origin velocity along its +x [m/s]
  double lateralSpeed() const;     // ... along its +y (left) [m/s]
  double yawRate() const;          // about the floor's normal [rad/s]
  RigidState base() const;
  const btMatrix3x3& floorAxes() const { return R_WF_; }  // the floor's frame in the world
  btVector3 wheelCentre(int k) const;
  btVector3 wheelAngularVelocity(int k) const;
  double kineticEnergy() const;    // chassis and wheels [J]
  double potentialEnergy() const;  // m·g·z of every CoM [J]
  const std::vector<WheelContactRecord>& contacts() const { return solver_->records(); }
  double meanSolverIterations() const { return solver_->meanIterations(); }
  // Velocity of the wheel material at a lever arm from the wheel centre (world axes), for slip.
  // The contact point moves with the wheel centre over a step, so it is named by its lever arm.
  btVector3 wheelPointVelocity(int k, const btVector3& lever_arm_W) const;

 private:
  int link_of_wheel_[kWheels];   // Bullet link index of wheel k
  btVector3 base_com_offset_L_;  // base CoM in the base link frame
  btQuaternion q_LC_;            // base link <- the base's principal axes (Bullet's base frame)
  btMatrix3x3 R_WF_;             // the floor's frame in the world (identity on a level floor)
  double g_;
  double dt_;
  std::vector<double> link_mass_;
  std::vector<btVector3> link_inertia_;
  double base_mass_;
  btVector3 base_inertia_;
  std::unique_ptr<btDefaultCollisionConfiguration> config_;
  std::unique_ptr<btCollisionDispatcher> dispatcher_;
  std::unique_ptr<btDbvtBroadphase> broadphase_;
  std::unique_ptr<WheelAlignedSolver> solver_;
  std::unique_ptr<btMultiBodyDynamicsWorld> world_;
  std::unique_ptr<btMultiBody> body_;
  std::vector<std::unique_ptr<btCollisionShape>> shapes_;
  std::vector<std::unique_ptr<btCollisionObject>> objects_;         // floor and colliders
  std::vector<std::unique_ptr<btMultiBodyGearConstraint>> chains_;  // per side: front to rear
};

}  // namespace amr
