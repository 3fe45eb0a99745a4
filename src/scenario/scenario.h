// A scenario file (worlds/*.yaml) resolved into everything a run needs. Format, one section each:
//   name, robot {urdf, motor, viscous_N_s_per_m}, floor {lateral_friction, rolling_friction_m},
//   route {strategy: sharp|smooth, waypoints_m, corner_radius_m}, limits {v_max_m_s, a_max_m_s2,
//   w_max_rad_s, alpha_max_rad_s2}, driver {supply_V, current_limit_A}, battery
//   {accepts_regeneration}, controller {Kp_V_per_rad_s, Ki_V_per_rad, feedforward:
//   paper|extended|none}, sim {dt_s, log_interval_s, gravity_m_s2}.
// The analytic backend runs both variants (paper, extended) unless told one.
// Paths are relative to the scenario file. Unknown keys are errors.
#pragma once

#include <string>

#include "motor/datasheet.h"
#include "sim/run_config.h"
#include "trajectory/route.h"

namespace amr {

struct Scenario {
  std::string source;  // the file
  std::string urdf_path, motor_path;
  RunConfig run;
  Route route;
  MotionLimits limits;
  MotorDatasheet datasheet;
  MotorDerivation motor_derivation;
};

// The file shipped inside the binary that a bare `amrtwin run` uses, and the default robot.
constexpr const char* kDefaultScenario = "<embedded>/worlds/square_sharp_corners.yaml";

Scenario loadScenario(const std::string& path);

}  // namespace amr
