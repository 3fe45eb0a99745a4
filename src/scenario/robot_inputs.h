// The scenario's robot section as the URDF loader needs it, and the robot file's contact settings
// applied to the run where the scenario leaves them unset. Internal to the io library.
#pragma once

#include <string>

#include "io/yaml_reader.h"
#include "scenario/scenario_spec.h"
#include "urdf/urdf_loader.h"

namespace amr {

// robot.wheel_joints [names] and robot.package_paths {NAME: DIR relative to the scenario}, after
// the command line's --package-path (which is searched first).
UrdfOptions urdfOptions(const YamlMap& robot, const std::string& scenario_file);

// The wheels' <contact> stiffness and damping (when both given) and gazebo's μ1/μ2 ratio (as the
// ellipse law) for the settings the scenario does not give; a note in the robot's description
// each.
void applyRobotContact(RobotModel& robot, const GivenKeys& given, PhysicsSettings& physics);

}  // namespace amr
