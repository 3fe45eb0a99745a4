// Everything one run needs, resolved and validated: read-only for every backend.
#pragma once

#include <string>

#include "analytic/dynamics.h"
#include "analytic/kinematics.h"
#include "control/pose_tracker.h"
#include "control/wheel_controller.h"
#include "model/floor.h"
#include "model/robot_model.h"
#include "motor/dc_motor.h"
#include "sim/physics_settings.h"
#include "trajectory/profile.h"

namespace amr {

struct BatteryOptions {
  bool accepts_regeneration =
      true;  // else regenerated power is burnt in the driver's brake resistor
};

struct RunConfig {
  std::string name;
  RobotModel robot;
  FloorParams floor;
  PhysicsSettings physics;
  AnalyticParams analytic;  // the plant of the analytic backend (its variant chosen here)
  Variant feedforward = Variant::Extended;  // the controller's inverse model
  bool use_feedforward = true;
  MotorParams motor;
  DriverLimits driver;
  ControllerGains gains;
  bool pose_tracking = false;  // correct the command from the pose error (physics backend)
  PoseTrackingGains tracking;
  BatteryOptions battery;
  double paper_torque_constant_Nm_per_A = 0.32;  // converts ∫|τ| into the paper's "current"
  Profile profile;
  Pose2 start;
  double dt_s = 1e-3;
  double log_interval_s = 0.01;
  // The log rows a run holds in memory, for the pictures: a longer log holds every k-th row there
  // and streams every row to a temporary file (BackendResult::full_log), so memory stays flat.
  long max_kept_log_rows = 20000;

  // The analytic parameters with another variant (same robot, same friction).
  AnalyticParams analyticAs(Variant v) const {
    AnalyticParams p = analytic;
    p.variant = v;
    return p;
  }
};

// Sets the robot and the analytic parameters lumped from it, the floor, the motor and the physics
// settings (which must be set first): m, Iz, R, L, a, J, the contact law and, from Bullet's
// friction combination rules, μs and μr.
void setRobot(RunConfig& cfg, RobotModel robot);

// The wheel contact law for the physics backend and the extended variant that models it.
void setContactLaw(RunConfig& cfg, ContactLaw law, double longitudinal_friction_ratio = 1.0);

// Adds a payload [kg] to the root link, spread like its own mass (inertia scaled in proportion),
// and re-lumps the model.
void addPayload(RunConfig& cfg, double payload_kg);

}  // namespace amr
