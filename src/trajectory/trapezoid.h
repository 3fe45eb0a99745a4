// Time-optimal 1-D motion over a distance under speed and acceleration limits, from a given start
// speed to a given end speed: accelerate, cruise, decelerate (a triangle when too short to cruise).
#pragma once

#include <vector>

namespace amr {

struct TrapezoidPhase {
  double duration_s;
  double v0;  // speed at the phase start (m/s or rad/s)
  double a;   // constant acceleration over the phase
};

// Returns the phases, or an empty vector when the end speed cannot be reached within the distance.
// Requires distance >= 0, 0 <= v_start, v_end <= v_max, a_max > 0.
std::vector<TrapezoidPhase> trapezoid(double distance, double v_start, double v_end, double v_max,
                                      double a_max);

}  // namespace amr
