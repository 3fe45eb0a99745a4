// What pictures a run writes (plain settings: read from a scenario's `pictures` section and the
// command line).
#pragma once

#include <vector>

namespace amr {

struct PictureOptions {
  bool enabled = true;
  int width_px = 640, height_px = 480;  // snapshots
  std::vector<double> extra_times_s;    // snapshots at these times, beside the events
};

}  // namespace amr
