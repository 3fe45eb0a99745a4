// Every key with its unit, default and range: the parameter registry (scenario/param_registry.h).
// A scenario file (worlds/*.yaml) resolved into everything a run needs. Format, one section each:
//   name,
//   robot {urdf, motor, viscous_N_s_per_m, payload_kg, com_offset_x_m, com_offset_y_m,
//     wheel_radius_scale (model/robot_adjustments.h), motor_params {winding_resistance_ohm,
//     torque_constant_Nm_per_A, gear_efficiency, friction_torque_Nm} (replacing what the
//     datasheet's derivation gives, at the output shaft), wheel_joints: [names] (default: found by
//     their round collisions), package_paths {NAME: DIR} (package://NAME/..., DIR relative to the
//     scenario), drive: per_wheel|per_side (default per_wheel: a motor a wheel; per_side: one motor
//     a side drives both of its wheels through a chain, model/drive_topology.h)},
//   floor {lateral_friction, rolling_friction_m, grade_percent (slope, 0-50 %), grade_heading_deg
//     (the uphill direction about +z from +x)},
//   route {strategy: sharp|smooth, one of waypoints_m | vda5050_order (a VDA 5050 2.x order, JSON)
//     | waypoints_csv (x,y[,v_max]), corner_radius_m},
//   limits {v_max_m_s, a_max_m_s2, w_max_rad_s, alpha_max_rad_s2},
//   driver {supply_V (default: the motor's nominal_voltage_V), current_limit_A},
//   battery: ideal | PRESET or {preset | file, capacity_Ah, initial_soc, cutoff_V, cutoff_delay_s,
//     R0_ohm, charge_efficiency, accepts_regeneration},
//   mission {repeat: N | until_empty, until_soc, dwell_s, standby_W, max_duration_s},
//   controller {Kp_V_per_rad_s, Ki_V_per_rad (default: derived from the motor and the wheel's
//     inertia, control/derived_gains.h), feedforward: paper|extended|none, pose_tracking
//     {k_x_per_s, k_y_per_m2, k_theta_per_m, deadband_m, deadband_rad}},
//   physics {contact_law: circle|ellipse|pyramid (default circle, Coulomb's friction circle at
//     each wheel), longitudinal_friction_ratio (ellipse only: μ_longitudinal/μ_lateral,
//     dimensionless, default 1), contact_stiffness_N_per_m, contact_damping_N_s_per_m,
//     solver_iterations, settle_s},
//   pictures {width_px, height_px, times_s: [..], camera_distance_m, camera_elevation_deg,
//     camera_azimuth_deg, fov_deg},
//   sim {dt_s, log_interval_s, gravity_m_s2}.
// The analytic backend runs both variants (paper, extended) unless told one.
// Paths are relative to the scenario file. Unknown keys are errors.
#pragma once

#include <ostream>
#include <string>
#include <vector>

#include "io/embedded.h"
#include "model/robot_adjustments.h"
#include "motor/datasheet.h"
#include "scenario/picture_options.h"
#include "sim/run_config.h"
#include "trajectory/route.h"

namespace amr {

// How a scenario is read: the command line's say over the checks.
struct LoadOptions {
  bool allow_large = false;  // --allow-large: work bounds limits::kLargeWorkFactor times larger
};

struct Scenario {
  std::string source;  // the file
  std::string urdf_path, motor_path;
  std::string battery_path;  // the battery preset or file ("" for the ideal battery)
  RunConfig run;
  Route route;
  MotionLimits limits;
  MotorDatasheet datasheet;
  MotorDerivation motor_derivation;
  // The robot as its URDF describes it and what the scenario changes of it (run.robot is the
  // result): a calibration applies its trial values to these (src/calibrate/).
  RobotDescription urdf_description;
  RobotAdjustments robot_adjustments;
  PictureOptions pictures;
  LoadOptions options;  // what it was read under; a sweep checks its cases under the same
  // Values the scenario left out that were derived rather than defaulted (for the summary):
  // driver.supply_V from the motor's rated voltage, the wheel PI gains (control/derived_gains.h).
  std::vector<std::string> derived_defaults;
};

// The file shipped inside the binary that a bare `amrtwin run` uses, and the default robot.
constexpr const char* kDefaultScenario = "<embedded>/worlds/square_sharp_corners.yaml";

Scenario loadScenario(const std::string& path, const LoadOptions& options = {});
// The same for a scenario's text not (yet) in a file: `f.name` is where it is to be, the folder
// its relative paths are resolved against (amrtwin init checks what it will write).
Scenario loadScenarioText(const TextFile& f, const LoadOptions& options = {});
// Every file the scenario was read from: itself, the URDF, the motor datasheet, mesh files.
std::vector<std::string> inputFiles(const Scenario& sc);
// What loading each robot file changed, assumed and found implausible (its notes and warnings in
// full, the count of assumptions), once per URDF; what a route file held that the route does not
// use or gives no time (its notes), once per file.
void printInputNotes(const std::vector<Scenario>& loaded, std::ostream& out);

}  // namespace amr
