// Scripted manoeuvres for engine-vs-model tests: the default robot and scenario with a profile
// built piece by piece, and averages over a window of the decimated log.
#pragma once

#include <functional>

#include "results/run_result.h"
#include "scenario/scenario.h"
#include "trajectory/maneuvers.h"

namespace amr::test {

inline RunConfig defaultRun() {
  return loadScenario(AMRTWIN_SOURCE_DIR "/worlds/square_sharp_corners.yaml").run;
}

// Accelerate at a to v, cruise for `cruise_s`, stop.
inline Profile straight(double v, double a, double cruise_s) {
  Profile p;
  p.append(v / a, 0, a, 0, 0);
  p.append(cruise_s, v, 0, 0, 0);
  p.append(v / a, v, -a, 0, 0);
  return p;
}

// One smooth corner: accelerate at a to v, 0.5 s straight, the yaw rate up at alpha to w_peak and
// straight down (a clothoid pair, w_peak²/alpha of turn), 0.5 s straight, stop.
inline Profile smoothCorner(double v, double a, double alpha, double w_peak) {
  Profile p;
  p.append(v / a, 0, a, 0, 0);
  p.append(0.5, v, 0, 0, 0);
  p.append(w_peak / alpha, v, 0, 0, alpha);
  p.append(w_peak / alpha, v, 0, w_peak, -alpha);
  p.append(0.5, v, 0, 0, 0);
  p.append(v / a, v, -a, 0, 0);
  return p;
}

using amr::arc;
using amr::turnInPlace;

// Mean of f(row) over log rows with t in [t0, t1].
inline double mean(const BackendResult& r, double t0, double t1,
                   const std::function<double(const LogRow&)>& f) {
  double s = 0;
  int n = 0;
  for (const LogRow& row : r.log)
    if (row.t_s >= t0 && row.t_s <= t1) {
      s += f(row);
      ++n;
    }
  return n ? s / n : 0.0;
}

}  // namespace amr::test
