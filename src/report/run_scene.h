// What a run's snapshots and videos share: the backend shown solid, the commanded path, the
// scene with the paths, and what the overviews frame.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "render/scene.h"
#include "run/scenario_run.h"
#include "scenario/picture_options.h"

namespace amr {

// The overview from above leaves 0.35 m free around the framed points: a robot's half-width more
// than the paths, which are drawn at the robot's centre.
constexpr double kOverviewMargin_m = 0.35;

// The backend whose robot the pictures show solid: contact physics if it ran.
const BackendResult& shownBackend(const ScenarioRun& run);
// The commanded path, as often as the kept log rows: bounded for any length of run.
std::vector<Eigen::Vector2d> commandedPath(const ScenarioRun& run);
// A backend's colour (report/plot.h backendColour) as the renderer's 0-1 RGB.
Eigen::Vector3d rgbUnit(const std::string& backend);

struct RunScene {
  // The robot, the waypoints, the commanded path (paths[0]) then each backend's driven path,
  // and a floor that reaches past every framed point.
  Scene scene;
  // The waypoints, every path, the robot's bounding sphere where the shown backend ended;
  // and their bounding rectangle (world x, y).
  std::vector<Eigen::Vector3d> framed;
  Eigen::Vector2d lo, hi;
  double robot_radius_m = 0;
  RobotPose end;  // the shown backend's robot when the profile ends
};
RunScene runScene(const ScenarioRun& run);

// The distance of a close-up camera (the event snapshots, the video's chase view): the options'
// camera distance, else the robot's bounding sphere across kCloseUpFill of an image of
// `aspect` (width / height).
double closeUpDistance(const RunScene& rs, const PictureOptions& opt, double aspect);

}  // namespace amr
