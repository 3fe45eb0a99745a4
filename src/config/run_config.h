// Everything one run needs: the twin's description and the run's settings.
#pragma once

#include <string>

#include "analytic/dynamics.h"
#include "analytic/kinematics.h"
#include "battery/battery.h"
#include "config/physics_settings.h"
#include "control/pose_tracker.h"
#include "control/wheel_controller.h"
#include "model/drive_topology.h"
#include "model/floor.h"
#include "model/robot_model.h"
#include "motor/dc_motor.h"
#include "trajectory/profile.h"

namespace amr {

struct BatteryOptions {
  bool accepts_regeneration =
      true;             // else regenerated power is burnt in the driver's brake resistor
  BatteryParams model;  // ideal: the driver's supply_V, no state of charge
};

// A shift: the mission (the route and back to its start pose) driven again and again, with a
// dwell at rest after each, until a count, a state of charge or the battery's cutoff.
struct MissionOptions {
  bool enabled = false;  // false: one run of the profile, no dwell (the classic run)
  int repeat = 1;        // missions to drive; 0: until until_soc or the cutoff
  double until_soc = 0;  // repeat 0: stop after the mission that ends at or below this SoC
  double dwell_s = 0;    // [s] at rest after each mission (loading, a stop)
  double standby_W = 0;  // [W] the electronics, drawn from the battery all the time
  double max_duration_s = 8 * 3600.0;  // [s] repeat 0: a run ends here if the battery lasts
};

// The world the robot drives in.
struct WorldParams {
  double gravity_m_s2 = 9.81;  // g, along −z of the world
};

// The twin as resolved from a scenario: the robot, its drivetrain, its battery and the world it
// drives in. A backend is built from it and never changes it; what is lumped from it (the analytic
// parameters) is computed where a backend is built (lumpedAnalytic), never stored beside it.
struct TwinDescription {
  RobotModel robot;
  DriveTopology drive = DriveTopology::PerWheel;  // robot.drive: per_wheel | per_side
  double viscous_N_s_per_m = 0;                   // μv per unit wheel-rim speed (robot.viscous_*)
  FloorParams floor;
  WorldParams world;
  PhysicsSettings physics;
  MotorParams motor;
  DriverLimits driver;
  BatteryOptions battery;
};

// How one run drives the twin: the analytic plant's variant, the controller, the profile from a
// start pose, the time step, the log and the progress line.
struct RunSettings {
  std::string name;
  Variant variant = Variant::Paper;         // the analytic backend's plant
  Variant feedforward = Variant::Extended;  // the controller's inverse model
  bool use_feedforward = true;
  ControllerGains gains;
  bool pose_tracking = false;  // correct the command from the pose error (physics backend)
  PoseTrackingGains tracking;
  MissionOptions mission;
  bool show_progress = false;  // a progress line on stderr for long runs (a terminal's)
  double paper_torque_constant_Nm_per_A = 0.32;  // converts ∫|τ| into the paper's "current"
  Profile profile;
  Pose2 start;
  double dt_s = 1e-3;
  double log_interval_s = 0.01;
  bool log_time_series = true;  // false: no log rows, only the totals (sweeps, searches)
  // The log rows a run holds in memory, for the pictures: a longer log holds every k-th row there
  // and streams every row to a temporary file (BackendResult::full_log), so memory stays flat.
  long max_kept_log_rows = 20000;
};

// Everything one run needs, resolved and validated: read-only for every backend. The description
// and the settings are separate parts, each passed alone where only it is needed.
struct RunConfig : TwinDescription, RunSettings {};

// The battery is modelled or the run is a mission: SoC, terminal voltage and the battery's own
// accounting are reported. False for today's single run on an ideal bus.
inline bool batteryAccounting(const RunConfig& cfg) {
  return !cfg.battery.model.ideal || cfg.mission.enabled;
}

// The run's longest duration [s] and its missions (1 for a single run): bounds for the work
// check, the log and the watchdog.
double plannedDuration(const RunConfig& cfg);
long plannedMissions(const RunConfig& cfg);

// The analytic parameters of a variant lumped from the description: m, Iz, R, L, a, J, μv, g,
// the slope, the contact law, the CoM, the drive and, from the wheel-floor pair
// (model/floor_contact.h), μs and μr. Computed where a backend or a model is built, never stored:
// J per wheel holds the wheel's spin inertia and its share of the rotor inertia (a whole rotor
// per wheel, or per side half of the side's one).
AnalyticParams lumpedAnalytic(const TwinDescription& d, Variant variant);

// Adds a payload [kg] to the root link, spread like its own mass (inertia scaled in proportion).
void addPayload(TwinDescription& d, double payload_kg);

}  // namespace amr
