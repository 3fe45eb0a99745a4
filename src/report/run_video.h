// A video of one scenario's run, rendered offscreen from the logged states: the overview from
// above (left) and a camera following the robot (right), the backend shown in the snapshots solid
// and every other backend's robot as a ghost in its colour, the commanded path, and a strip below
// with the time, speed, battery current and state of charge of the solid robot.
#pragma once

#include <cstddef>
#include <functional>
#include <string>

#include "render/camera.h"
#include "run/scenario_run.h"
#include "scenario/picture_options.h"

namespace amr {

// Frames a second of video; each of the two views' size, and the text strip's height beneath
// them. Small on purpose: a frame costs about 2 ms to draw at this size on one core (llvmpipe),
// and the default run's four experiments are 157 s, 3900 frames.
constexpr int kVideoFps = 25;
constexpr int kVideoViewWidth_px = 320, kVideoViewHeight_px = 240, kVideoStripHeight_px = 20;
constexpr int kVideoWidth_px = 2 * kVideoViewWidth_px;
constexpr int kVideoHeight_px = kVideoViewHeight_px + kVideoStripHeight_px;
// A video is at most 10 minutes (15 000 frames): a longer run (a shift of missions) is played
// faster than pictures.video_speed asks, as fast as fits.
constexpr int kMaxVideoFrames = 15000;

struct VideoPlan {
  double speed = 1;  // seconds of the run a second of video
  int frames = 0;    // at t = k·speed/kVideoFps, k = 0 … frames-1: the run's start to its end
  Camera overview;   // the left view (the frame's columns 0 … kVideoViewWidth_px-1, rows from 0)
  double frameTime(int k) const { return k * speed / kVideoFps; }
};
VideoPlan videoPlan(const ScenarioRun& run, const PictureOptions& opt);

struct VideoFigure {
  std::string file, poster;  // relative to the run folder (the poster: a PNG of the middle frame)
  std::string mime;          // the container's, for <source type=...>
  std::string caption;
};

// Each mesh visual of the robot is drawn in the video from a copy of at most this many triangles
// (render/mesh_decimation.h): a robot is at most ~150 px across in the chase view, where a copy
// this size keeps its outline to a pixel or two, and the frame costs about what the default
// robot's does (a Husky's 36 000 file triangles a copy took 73 ms a frame, 50 times the default
// robot's; docs/own_robot.md, "Videos of mesh robots", measures it).
constexpr std::size_t kVideoMeshTriangles = 150;

// Writes `dir`/run.<mp4|webm> and `dir`/poster.png; `rel` prefixes the returned paths.
// `frame_done` (if set) is called after each frame is encoded, from the drawing thread.
VideoFigure writeRunVideo(const ScenarioRun& run, const PictureOptions& opt, const std::string& dir,
                          const std::string& rel,
                          const std::function<void()>& frame_done = nullptr);

}  // namespace amr
