// A scenario as its file gives it, before anything is derived: every key read and range-checked,
// the files it names read, and where each value came from (for file:line errors). resolve()
// (scenario/scenario.h) turns it into the Scenario a run needs: the motor derived from its
// datasheet, the driver's supply, absent gains, the robot built from its URDF and adjustments,
// the profile, the start pose and the load-time checks. The loader, every sweep case and every
// calibration trial go through it: a case or a trial edits a copy of the spec (through the
// parameter registry's setters) and resolves it again.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "config/run_config.h"
#include "io/embedded.h"
#include "model/robot_adjustments.h"
#include "model/robot_description.h"
#include "motor/datasheet.h"
#include "scenario/picture_options.h"
#include "scenario/run_checks.h"
#include "trajectory/route.h"

namespace amr {

// How a scenario is read: the command line's say over the checks.
struct LoadOptions {
  bool allow_large = false;  // --allow-large: work bounds limits::kLargeWorkFactor times larger
};

// robot.motor_params: the datasheet's derived values replaced where given (at the output shaft).
struct MotorOverrides {
  std::optional<double> Ra_ohm, friction_torque_Nm, torque_constant_Nm_per_A, gear_efficiency;
};

// Keys whose absence is resolved from elsewhere rather than from the struct's default.
struct GivenKeys {
  bool supply_V = false;        // else the motor's rated voltage (or the battery's OCV)
  bool Kp = false, Ki = false;  // else derived (control/derived_gains.h)
  bool contact_law = false;     // else the URDF's gazebo μ1/μ2 may choose the ellipse
  bool contact_stiffness = false, contact_damping = false;  // else the URDF's <contact>
};

// Where the values resolve() checks came from: the scenario's lines, or a sweep case's values.
struct SpecSites {
  RunCheckSites run;
  InputLocation route;                     // the route's waypoints key
  std::vector<InputLocation> waypoint_at;  // one per waypoint where the file gives them
  std::string route_expected = "a route the limits can drive";
  InputLocation route_plan;  // route.allow_for_slide or reference_point, where given
};

struct ScenarioSpec {
  std::string source;  // the file
  LoadOptions options;
  std::string urdf_path, motor_path;
  std::string battery_path;  // the battery preset or file ("" for the ideal battery)
  // The run's values as the file gives them: robot, motor, profile and start unset; the driver's
  // supply and the gains only where `given` says so.
  RunConfig given_run;
  GivenKeys given;
  TextFile urdf;  // its text, for the URDF's line in an error
  RobotDescription urdf_description;
  RobotAdjustments robot_adjustments;
  MotorDatasheet datasheet;
  MotorOverrides motor_params;
  Route route;
  std::map<std::string, double> action_durations_s;  // [s] by actionType (orders over MQTT too)
  MotionLimits limits;
  PictureOptions pictures;
  SpecSites at;
};

}  // namespace amr
