#include "report/run_video.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <optional>
#include <stdexcept>

#include "common/interrupt.h"
#include "render/bitmap_text.h"
#include "render/offscreen_renderer.h"
#include "report/log_playback.h"
#include "report/run_scene.h"
#include "urdf/mesh_loader.h"
#include "video/video_encoder.h"

namespace amr {
namespace {

// Drawn without supersampling: at this size a frame's cost is the rasteriser's per pixel.
constexpr int kVideoSupersample = 1;
// A frame time within this of the run's end is its end (the frame counts round the duration).
constexpr double kFrameRounding = 1e-6;
// The chase view's floor reaches this many camera distances around the robot: past the far
// edge of the view at the snapshots' elevation (31°, a 45° field of view: the top ray meets the
// floor 3.4 camera distances away), not the whole floor a long route needs.
constexpr double kChaseFloorReach = 4.0;
// The commanded path's points at least 2 cm apart: under a pixel of the overview of a 1 m square
// (3 mm a pixel), a line segment fewer for every 20 ms of a route logged every 10 ms.
constexpr double kPathStep_m = 0.02;
// The overview redraws only a square of this side around the robots when they all fit in it, over
// the same square of its background: llvmpipe's cost is per pixel, and the robots cover few. The
// robots' bounding circles get 2 px more: the rasteriser's rounding at their edges.
constexpr int kOverviewPatch_px = 96;
constexpr double kPatchMargin_px = 2.0;
// The wheels' circles in 16 segments: a wheel of the default robot is 15 px in radius in the chase
// view, where 16 segments stray 0.3 px from the circle; half the triangles of the snapshots' 32.
constexpr int kVideoCircleSegments = 16;
// Ghosts: the other backends' robots, see-through enough to show the solid one inside them.
constexpr double kGhostOpacity = 0.35;
// The text strip: white 5×7 text, doubled, on dark grey; the views' labels undoubled on a panel.
constexpr int kStripTextScale = 2, kLabelScale = 1;
const Eigen::Vector3i kStripRgb{40, 44, 52}, kTextRgb{255, 255, 255};

std::vector<Eigen::Vector2d> decimated(const std::vector<Eigen::Vector2d>& path) {
  std::vector<Eigen::Vector2d> out;
  for (const auto& p : path)
    if (out.empty() || (p - out.back()).norm() >= kPathStep_m) out.push_back(p);
  if (!path.empty() && out.back() != path.back()) out.push_back(path.back());
  return out;
}

std::string strip(const LogRow& row, bool battery, double speed) {
  char buf[160];
  const int n = std::snprintf(buf, sizeof buf, "t %7.2f s   v %5.2f m/s   I %6.2f A", row.t_s,
                              row.v_m_s, row.battery_current_A);
  std::string s(buf, static_cast<size_t>(n));
  if (battery) {
    std::snprintf(buf, sizeof buf, "   SoC %5.1f %%", 100 * row.soc);
    s += buf;
  }
  if (speed != 1) {
    std::snprintf(buf, sizeof buf, "   %gx", speed);
    s += buf;
  }
  return s;
}

void label(Image& view, const std::string& text) {
  const int pad = 3;
  fillRect(view, 0, 0, textWidth(text, kLabelScale) + 2 * pad, kGlyphHeight + 2 * pad, kStripRgb,
           0.7);
  drawText(view, pad, pad, text, kLabelScale, kTextRgb);
}

// The top-left corner of the kOverviewPatch_px square of `overview`'s image that holds every
// robot's bounding circle, if one does.
std::optional<std::array<int, 2>> robotsPatch(const Camera& overview, const Scene& scene,
                                              double radius_m) {
  const double m_per_px = 2 * overview.top_down_half_height_m / overview.height_px;
  const double r = radius_m / m_per_px + kPatchMargin_px;
  Eigen::Vector2d lo = Eigen::Vector2d::Constant(1e300), hi = -lo;
  const auto take = [&](const RobotPose& p) {
    double x, y;
    overview.project({p.x_m, p.y_m, 0.0}, x, y);
    lo = lo.cwiseMin(Eigen::Vector2d(x - r, y - r));
    hi = hi.cwiseMax(Eigen::Vector2d(x + r, y + r));
  };
  for (const auto& p : scene.robots) take(p);
  for (const auto& g : scene.ghosts) take(g.pose);
  if ((hi - lo).maxCoeff() > kOverviewPatch_px) return std::nullopt;
  const auto corner = [](double mid, int size) {
    return std::clamp(static_cast<int>(std::lround(mid - 0.5 * kOverviewPatch_px)), 0,
                      size - kOverviewPatch_px);
  };
  return std::array<int, 2>{corner(0.5 * (lo.x() + hi.x()), overview.width_px),
                            corner(0.5 * (lo.y() + hi.y()), overview.height_px)};
}

// The camera that draws the patch at `corner` of `overview`'s image: the same scale, pixel for
// pixel.
Camera patchCamera(const Camera& overview, const std::array<int, 2>& corner) {
  Camera c = overview;
  const double m_per_px = 2 * overview.top_down_half_height_m / overview.height_px;
  c.width_px = c.height_px = kOverviewPatch_px;
  c.top_down_half_height_m = 0.5 * kOverviewPatch_px * m_per_px;
  // Image x runs along world x, image y against world y.
  const double dx = (corner[0] + 0.5 * kOverviewPatch_px - 0.5 * overview.width_px) * m_per_px,
               dy = -(corner[1] + 0.5 * kOverviewPatch_px - 0.5 * overview.height_px) * m_per_px;
  c.target_m += Eigen::Vector3d(dx, dy, 0);
  c.eye_m += Eigen::Vector3d(dx, dy, 0);
  return c;
}

// The w × h block of `img` at (x0, y0).
Image crop(const Image& img, int x0, int y0, int w, int h) {
  Image out;
  out.width = w;
  out.height = h;
  out.rgb.resize(static_cast<size_t>(w) * h * 3);
  for (int y = 0; y < h; ++y)
    std::copy_n(img.at(x0, y0 + y), 3 * w, &out.rgb[static_cast<size_t>(y) * w * 3]);
  return out;
}

// Copies `part` into `img` with its top-left corner at (x0, y0).
void paste(const Image& part, Image& img, int x0, int y0) {
  for (int y = 0; y < part.height; ++y)
    std::copy_n(part.at(0, y), 3 * part.width,
                &img.rgb[(static_cast<size_t>(y0 + y) * img.width + x0) * 3]);
}

// What the caption says of the robot's meshes when the video drew lighter copies of them.
std::string meshNote(const RobotModel& robot) {
  std::size_t meshes = 0, lighter = 0, file_triangles = 0, drawn = 0;
  for (const LinkDesc& l : robot.description.links)
    for (const Shape& shape : l.visuals) {
      if (shape.type != ShapeType::Mesh) continue;
      const std::size_t n = loadMesh(shape.mesh_file).positions.size() / 3;
      ++meshes;
      file_triangles += n;
      drawn += std::min(n, kVideoMeshTriangles);
      lighter += n > kVideoMeshTriangles;
    }
  if (lighter == 0) return "";
  char b[256];
  std::snprintf(
      b, sizeof b,
      "; %zu of the robot's %zu meshes drawn from copies of at most %zu triangles (vertex "
      "clustering): at most %zu triangles a robot for its files' %zu",
      lighter, meshes, kVideoMeshTriangles, drawn, file_triangles);
  return b;
}

}  // namespace

VideoPlan videoPlan(const ScenarioRun& run, const PictureOptions& opt) {
  VideoPlan plan;
  const double run_s = shownBackend(run).duration_s;
  plan.speed = std::max(opt.video_speed, run_s * kVideoFps / (kMaxVideoFrames - 1));
  plan.frames = static_cast<int>(std::floor(run_s * kVideoFps / plan.speed + kFrameRounding)) + 1;
  const RunScene rs = runScene(run);
  plan.overview =
      topDownFraming(rs.lo, rs.hi, kVideoViewWidth_px, kVideoViewHeight_px, kOverviewMargin_m);
  return plan;
}

VideoFigure writeRunVideo(const ScenarioRun& run, const PictureOptions& opt, const std::string& dir,
                          const std::string& rel, const std::function<void()>& frame_done) {
  const VideoPlan plan = videoPlan(run, opt);
  RunScene rs = runScene(run);
  Scene& scene = rs.scene;
  scene.circle_segments = kVideoCircleSegments;
  scene.mesh_triangles = kVideoMeshTriangles;
  scene.paths.resize(1);  // the commanded path: the driven ones would show where a robot goes
  scene.paths[0].points_m = decimated(scene.paths[0].points_m);
  const double chase_m =
      closeUpDistance(rs, opt, static_cast<double>(kVideoViewWidth_px) / kVideoViewHeight_px);
  const BackendResult& shown = shownBackend(run);
  if (shown.log.empty()) throw std::logic_error("a run's video needs its log (time series on)");
  std::vector<LogPlayback> ghosts;
  std::vector<Eigen::Vector3d> ghost_rgb;
  for (const auto& r : run.results)
    if (&r != &shown) {
      ghosts.emplace_back(r);
      ghost_rgb.push_back(rgbUnit(r.backend));
    }
  LogPlayback solid(shown);
  const bool battery = shown.battery.present;

  const std::string name = std::string("run.") + videoFormat().extension;
  std::filesystem::create_directories(dir);
  VideoEncoder video(dir + "/" + name, kVideoWidth_px, kVideoHeight_px, kVideoFps);
  OffscreenRenderer renderer(kVideoSupersample), patch_renderer(kVideoSupersample);

  const Image backdrop = renderer.render(scene, plan.overview);  // the overview without robots
  scene.floor_extent_m = std::min(scene.floor_extent_m, kChaseFloorReach * chase_m);  // chase only
  Image view, patch, frame;
  frame.width = kVideoWidth_px;
  frame.height = kVideoHeight_px;
  frame.rgb.resize(static_cast<size_t>(frame.width) * frame.height * 3);  // every pixel drawn
  for (int k = 0; k < plan.frames; ++k) {
    throwIfInterrupted();
    const double t = plan.frameTime(k);
    const RobotPose p = solid.poseAt(t);
    scene.robots = {p};
    scene.ghosts.clear();
    for (size_t g = 0; g < ghosts.size(); ++g)
      scene.ghosts.push_back({ghosts[g].poseAt(t), ghost_rgb[g], kGhostOpacity});

    if (const auto corner = robotsPatch(plan.overview, scene, rs.robot_radius_m)) {
      const Image behind =
          crop(backdrop, (*corner)[0], (*corner)[1], kOverviewPatch_px, kOverviewPatch_px);
      scene.backdrop = &behind;
      patch_renderer.render(scene, patchCamera(plan.overview, *corner), patch);
      view = backdrop;
      paste(patch, view, (*corner)[0], (*corner)[1]);
    } else {
      scene.backdrop = &backdrop;
      renderer.render(scene, plan.overview, view);
    }
    scene.backdrop = nullptr;
    label(view, "from above");
    paste(view, frame, 0, 0);

    scene.floor_centre_m = Eigen::Vector2d(p.x_m, p.y_m);
    renderer.render(
        scene,
        obliqueView({p.x_m, p.y_m, 0.05}, chase_m, kVideoViewWidth_px, kVideoViewHeight_px,
                    opt.camera_elevation_deg, opt.camera_azimuth_deg, opt.fov_deg),
        view);
    label(view, "following the robot");
    paste(view, frame, kVideoViewWidth_px, 0);

    fillRect(frame, 0, kVideoViewHeight_px, frame.width, kVideoStripHeight_px, kStripRgb, 1);
    drawText(frame, 6, kVideoViewHeight_px + (kVideoStripHeight_px - kGlyphHeight * 2) / 2,
             strip(*solid.rowAt(t), battery, plan.speed), kStripTextScale, kTextRgb);
    video.add(frame);
    if (k == plan.frames / 2) writePng(frame, dir + "/poster.png");
    if (frame_done) frame_done();
  }
  video.finish();

  char pace[32] = "real time", caption[256];
  if (plan.speed != 1) std::snprintf(pace, sizeof pace, "%g times real time", plan.speed);
  std::snprintf(caption, sizeof caption,
                "The run at %s: from above and following the robot; %s solid, the other backends "
                "as ghosts in their colours, the commanded path in grey",
                pace, shown.backend.c_str());
  return {rel + name, rel + "poster.png", videoFormat().mime, caption + meshNote(*scene.robot)};
}

}  // namespace amr
