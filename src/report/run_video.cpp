#include "report/run_video.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <stdexcept>

#include "common/interrupt.h"
#include "render/bitmap_text.h"
#include "render/offscreen_renderer.h"
#include "report/log_playback.h"
#include "report/run_scene.h"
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

// Copies `view` into `frame` with its top-left corner at column x0.
void place(const Image& view, Image& frame, int x0) {
  for (int y = 0; y < view.height; ++y)
    std::copy_n(view.at(0, y), 3 * view.width,
                &frame.rgb[(static_cast<size_t>(y) * frame.width + x0) * 3]);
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
                          const std::string& rel) {
  const VideoPlan plan = videoPlan(run, opt);
  RunScene rs = runScene(run);
  Scene& scene = rs.scene;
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
  OffscreenRenderer renderer(kVideoSupersample);

  const Image backdrop = renderer.render(scene, plan.overview);  // the overview without robots
  scene.floor_extent_m = std::min(scene.floor_extent_m, kChaseFloorReach * chase_m);  // chase only
  Image view, frame;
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

    scene.backdrop = &backdrop;
    renderer.render(scene, plan.overview, view);
    scene.backdrop = nullptr;
    label(view, "from above");
    place(view, frame, 0);

    scene.floor_centre_m = Eigen::Vector2d(p.x_m, p.y_m);
    renderer.render(
        scene,
        obliqueView({p.x_m, p.y_m, 0.05}, chase_m, kVideoViewWidth_px, kVideoViewHeight_px,
                    opt.camera_elevation_deg, opt.camera_azimuth_deg, opt.fov_deg),
        view);
    label(view, "following the robot");
    place(view, frame, kVideoViewWidth_px);

    fillRect(frame, 0, kVideoViewHeight_px, frame.width, kVideoStripHeight_px, kStripRgb, 1);
    drawText(frame, 6, kVideoViewHeight_px + (kVideoStripHeight_px - kGlyphHeight * 2) / 2,
             strip(*solid.rowAt(t), battery, plan.speed), kStripTextScale, kTextRgb);
    video.add(frame);
    if (k == plan.frames / 2) writePng(frame, dir + "/poster.png");
  }
  video.finish();

  char pace[32] = "real time", caption[256];
  if (plan.speed != 1) std::snprintf(pace, sizeof pace, "%g times real time", plan.speed);
  std::snprintf(caption, sizeof caption,
                "The run at %s: from above and following the robot; %s solid, the other backends "
                "as ghosts in their colours, the commanded path in grey",
                pace, shown.backend.c_str());
  return {rel + name, rel + "poster.png", videoFormat().mime, caption};
}

}  // namespace amr
