#include "report/run_scene.h"

#include <algorithm>
#include <cmath>

#include "common/angles.h"
#include "render/camera.h"
#include "report/log_playback.h"
#include "report/plot.h"
#include "results/run_accumulator.h"
#include "trajectory/commanded_path.h"

namespace amr {
namespace {

// The floor reaches this far past the farthest framed point: a perspective view's floor runs to
// its horizon-ward edge without showing the background.
constexpr double kFloorBeyondFramed_m = 2.5;
// A close-up shows the robot's bounding sphere across half the image's shorter half-side: the
// robot and the floor about a robot length around it (the default robot, r = 0.234 m: 1.15 m).
constexpr double kCloseUpFill = 0.5;

std::vector<Eigen::Vector2d> pathOf(const BackendResult& r) {
  std::vector<Eigen::Vector2d> p;
  for (const auto& row : r.log) p.emplace_back(row.pose.x_m, row.pose.y_m);
  return p;
}

}  // namespace

const BackendResult& shownBackend(const ScenarioRun& run) {
  for (const auto& r : run.results)
    if (r.id.physics() && !r.id.tracked) return r;
  return run.results.front();
}

std::vector<Eigen::Vector2d> commandedPath(const ScenarioRun& run) {
  const RunConfig& c = run.scenario->run;
  std::vector<Eigen::Vector2d> p;
  const LogSpacing s = logSpacing(c);
  for (const Pose2& q :
       amr::commandedPath(c.profile, c.start, c.dt_s, s.log_every_steps * s.keep_every_rows))
    p.emplace_back(q.x_m, q.y_m);
  return p;
}

Eigen::Vector3d rgbUnit(const std::string& backend) {
  return backendColour(backend).cast<double>() / 255.0;
}

RunScene runScene(const ScenarioRun& run) {
  const Scenario& sc = *run.scenario;
  RunScene rs;
  Scene& scene = rs.scene;
  scene.robot = &sc.run.robot;
  scene.waypoints_m = sc.route.waypoints_m;
  scene.paths.push_back({commandedPath(run), rgbUnit("command"), 1.5});
  for (const auto& r : run.results) scene.paths.push_back({pathOf(r), rgbUnit(r.backend), 2.0});
  rs.robot_radius_m = robotBoundingRadius(sc.run.robot.description);
  rs.end = LogPlayback(shownBackend(run)).poseAt(sc.run.profile.duration());
  const RobotPose& end = rs.end;
  for (const auto& w : sc.route.waypoints_m) rs.framed.emplace_back(w.x(), w.y(), 0.0);
  for (const Polyline& path : scene.paths)
    for (const auto& p : path.points_m) rs.framed.emplace_back(p.x(), p.y(), 0.0);
  for (int k = 0; k < 8; ++k) {
    const double a = k * kPi / 4;
    for (double z : {0.0, rs.robot_radius_m})
      rs.framed.emplace_back(end.x_m + rs.robot_radius_m * std::cos(a),
                             end.y_m + rs.robot_radius_m * std::sin(a), z);
  }
  rs.lo = rs.framed.front().head<2>();
  rs.hi = rs.lo;
  for (const auto& p : rs.framed) {
    rs.lo = rs.lo.cwiseMin(p.head<2>());
    rs.hi = rs.hi.cwiseMax(p.head<2>());
  }
  // The floor is centred on the waypoints (the renderer's rule) and reaches past every framed
  // point.
  Eigen::Vector2d centre = Eigen::Vector2d::Zero();
  for (const auto& w : sc.route.waypoints_m)
    centre += w / static_cast<double>(sc.route.waypoints_m.size());
  double reach = 0;
  for (const auto& p : rs.framed)
    reach = std::max(reach, (p.head<2>() - centre).cwiseAbs().maxCoeff());
  scene.floor_extent_m = reach + kFloorBeyondFramed_m;
  return rs;
}

double closeUpDistance(const RunScene& rs, const PictureOptions& opt, double aspect) {
  return opt.camera_distance_m.value_or(
      framingDistance(rs.robot_radius_m, opt.fov_deg, aspect, kCloseUpFill));
}

}  // namespace amr
