// What pictures a run writes: read from a scenario's `pictures` section, then overridden from
// the command line.
#pragma once

#include <optional>
#include <vector>

namespace amr {

struct PictureOptions {
  int width_px = 640, height_px = 480;  // snapshots
  std::vector<double> extra_times_s;    // snapshots at these times, beside the events
  // Event views: camera distance from the robot [m]; unset, the robot's bounding sphere spans
  // kCloseUpFill of the image (render/camera.h framingDistance).
  std::optional<double> chase_distance_m;
  double elevation_deg = 31.0;  // event and overview views: camera height angle
  double azimuth_deg = -130.0;  // ... and the direction it looks from (0: from +x)
  double fov_y_deg = 45.0;
  bool video = true;         // a video of the run beside the snapshots (report/run_video.h)
  double video_speed = 1.0;  // seconds of the run a second of video: 1 is real time
};

// Command-line settings: each given one replaces the scenario's.
struct PictureOverrides {
  bool enabled = true;
  bool video = true;  // false: no video whatever the scenario says (--no-video)
  std::optional<int> width_px, height_px;
  std::optional<double> chase_distance_m, elevation_deg, azimuth_deg, fov_y_deg;
  std::vector<double> extra_times_s;  // added to the scenario's

  PictureOptions applyTo(PictureOptions o) const {
    if (width_px) o.width_px = *width_px;
    if (height_px) o.height_px = *height_px;
    if (chase_distance_m) o.chase_distance_m = *chase_distance_m;
    if (elevation_deg) o.elevation_deg = *elevation_deg;
    if (azimuth_deg) o.azimuth_deg = *azimuth_deg;
    if (fov_y_deg) o.fov_y_deg = *fov_y_deg;
    o.video = o.video && video;
    o.extra_times_s.insert(o.extra_times_s.end(), extra_times_s.begin(), extra_times_s.end());
    return o;
  }
};

}  // namespace amr
