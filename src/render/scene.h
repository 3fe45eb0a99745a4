// What a picture shows, as plain data the renderer only reads: the robot (its URDF visuals) at a
// pose with its wheel angles, the floor, the waypoints and paths.
#pragma once

#include <Eigen/Core>
#include <array>
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "model/robot_model.h"
#include "render/image.h"

namespace amr {

// The floor's checker squares [m] (the snapshots' scale) and the waypoints' colour (RGB, 0-1).
constexpr double kFloorTile_m = 0.25;
constexpr double kWaypointRgb[3] = {0.95, 0.45, 0.05};
// The segments a circle is drawn with: the cylinders' treads and caps, the spheres' rings and the
// waypoint discs (Scene::circle_segments: fewer for a small robot's).
constexpr int kCircleSegments = 32;

struct Polyline {
  std::vector<Eigen::Vector2d> points_m;
  Eigen::Vector3d rgb{0, 0, 0};
  double width_px = 2.0;
};

struct RobotPose {
  double x_m = 0, y_m = 0, yaw_rad = 0;
  std::array<double, kWheels> wheel_angle_rad{};  // spin about each axle
};

// A copy of the robot drawn see-through in one colour, over the solid ones (another backend's
// robot beside the one shown solid).
struct GhostRobot {
  RobotPose pose;
  Eigen::Vector3d rgb{0.5, 0.5, 0.5};
  double opacity = 0.35;
};

struct Scene {
  const RobotModel* robot = nullptr;  // not owned
  std::vector<RobotPose> robots;      // one or more copies of the robot
  std::vector<GhostRobot> ghosts;
  std::vector<Eigen::Vector2d> waypoints_m;
  std::vector<Polyline> paths;
  double floor_extent_m = 3.0;  // the floor square's half size around its centre
  // The floor square's centre; unset, the waypoints' centre. Its squares lie on the same grid
  // wherever it is centred, so a camera that follows the robot can draw only the floor it sees.
  std::optional<Eigen::Vector2d> floor_centre_m;
  // Drawn in place of the floor, the paths and the waypoints: a picture of them from the same
  // camera at the renderer's full (supersampled) size; not owned. A fixed camera's frames then
  // draw only the robots: the floor of a long route is thousands of squares.
  const Image* backdrop = nullptr;
  // The robots' circles (wheels, spheres) in this many segments, a divisor of kCircleSegments:
  // fewer where a robot is small in the picture.
  int circle_segments = kCircleSegments;
  // Each mesh visual drawn from a copy of at most this many triangles (render/mesh_decimation.h),
  // 0: as its file has them. A robot a few dozen pixels across shows no more.
  std::size_t mesh_triangles = 0;
};

}  // namespace amr
