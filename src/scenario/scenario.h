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
//   floor {lateral_friction, rolling_friction_m, slip_velocity_m_s (the slip law's v_s, 0:
//     Coulomb; analytic/slip_law.h), grade_percent (slope, 0-50 %), grade_heading_deg (the uphill
//     direction about +z from +x)},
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
#include "motor/datasheet.h"
#include "scenario/scenario_spec.h"

namespace amr {

// A scenario resolved from its spec (scenario/scenario_spec.h, the values as the file gives them
// and where they came from) into everything a run needs.
struct Scenario : ScenarioSpec {
  RunConfig run;  // resolved: the robot, the motor, the supply, the gains, the profile, the start
  MotorDerivation motor_derivation;
  // Values the scenario left out that were derived rather than defaulted (for the summary):
  // driver.supply_V from the motor's rated voltage, the wheel PI gains (control/derived_gains.h).
  std::vector<std::string> derived_defaults;
};

// The one resolver: the spec's derived values computed and the load-time checks run
// (scenario/run_checks.h) at the spec's sites. Throws InputError.
Scenario resolve(const ScenarioSpec& spec);
// The file's keys read and range-checked, and the files it names read, at their lines.
ScenarioSpec readScenarioSpec(const TextFile& f, const LoadOptions& options = {});
// The spec a sweep case or a calibration trial edits and resolves again: the scenario's own, with
// its controller's gains as resolved (a case varies the robot, not its controller's tuning).
ScenarioSpec caseSpec(const Scenario& base);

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
