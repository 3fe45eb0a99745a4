// Steady manoeuvres as profiles: an in-place turn and a constant-radius arc, for the skidpad
// (run/skidpad.h) and the engine-vs-model tests.
#pragma once

#include "trajectory/profile.h"

namespace amr {

// Turn in place: ramp to w at alpha, hold for `hold_s`, ramp down.
inline Profile turnInPlace(double w, double alpha, double hold_s) {
  Profile p;
  p.append(w / alpha, 0, 0, 0, alpha);
  p.append(hold_s, 0, 0, w, 0);
  p.append(w / alpha, 0, 0, w, -alpha);
  return p;
}

// Accelerate to v, then ramp ω to v/r and hold the arc for `hold_s`.
inline Profile arc(double v, double r, double a, double alpha, double hold_s) {
  Profile p;
  const double w = v / r;
  p.append(v / a, 0, a, 0, 0);
  p.append(w / alpha, v, 0, 0, alpha);
  p.append(hold_s, v, 0, w, 0);
  return p;
}

}  // namespace amr
