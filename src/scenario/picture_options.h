// What pictures a run writes: read from a scenario's `pictures` section, then overridden from
// the command line. Each field is named as its key in that section (pictures.camera_distance_m,
// pictures.fov_deg, ...).
#pragma once

#include <optional>
#include <vector>

namespace amr {

struct PictureOptions {
  int width_px = 640, height_px = 480;  // snapshots
  std::vector<double> extra_times_s;    // snapshots at these times, beside the events
  // Event views: camera distance from the robot [m]; unset, the robot's bounding sphere spans
  // kCloseUpFill of the image (render/camera.h framingDistance).
  std::optional<double> camera_distance_m;
  double camera_elevation_deg = 31.0;  // event and overview views: camera height angle
  double camera_azimuth_deg = -130.0;  // ... and the direction it looks from (0: from +x)
  double fov_deg = 45.0;               // vertical field of view
  bool video = true;         // a video of the run beside the snapshots (report/run_video.h)
  double video_speed = 1.0;  // seconds of the run a second of video: 1 is real time
};

// Command-line settings: each given one replaces the scenario's.
struct PictureOverrides {
  bool enabled = true;
  bool video = true;  // false: no video whatever the scenario says (--no-video)
  std::optional<int> width_px, height_px;
  std::optional<double> camera_distance_m, camera_elevation_deg, camera_azimuth_deg, fov_deg;
  std::vector<double> extra_times_s;  // added to the scenario's

  PictureOptions applyTo(PictureOptions o) const {
    if (width_px) o.width_px = *width_px;
    if (height_px) o.height_px = *height_px;
    if (camera_distance_m) o.camera_distance_m = *camera_distance_m;
    if (camera_elevation_deg) o.camera_elevation_deg = *camera_elevation_deg;
    if (camera_azimuth_deg) o.camera_azimuth_deg = *camera_azimuth_deg;
    if (fov_deg) o.fov_deg = *fov_deg;
    o.video = o.video && video;
    o.extra_times_s.insert(o.extra_times_s.end(), extra_times_s.begin(), extra_times_s.end());
    return o;
  }
};

}  // namespace amr
