// Can the motors drive this profile, and how much faster could they? The motion limits (v, a, ω,
// α) are scaled together by s, and the largest s whose run keeps every motor inside its voltage
// and current limits is found by bisection on the extended analytic model, then checked once with
// contact physics.
#pragma once

#include "scenario/scenario.h"

namespace amr {

struct Feasibility {
  bool saturates_as_given = false;  // extended model, the scenario's own limits
  double max_scale = 0;             // largest s in [kMinScale, kMaxScale] without saturation
  MotionLimits limits_at_max;
  bool physics_saturates_at_max = false;
  bool bounded = true;  // false: no saturation even at kMaxScale
};

constexpr double kMinScale = 0.05, kMaxScale = 6.0;
constexpr int kBisections = 12;  // s to 0.1 % of the range

Feasibility findFeasibility(const Scenario& sc);

}  // namespace amr
