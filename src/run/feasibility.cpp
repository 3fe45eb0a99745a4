#include "run/feasibility.h"

#include "loop/analytic_backend.h"
#include "physics/physics_backend.h"

namespace amr {
namespace {

MotionLimits scaled(const MotionLimits& l, double s) {
  return {l.v_max_m_s * s, l.a_max_m_s2 * s, l.w_max_rad_s * s, l.alpha_max_rad_s2 * s};
}

// The run at scale s, without a time series; false when the route cannot be driven at all.
bool runAt(const Scenario& sc, double s, bool physics, bool& saturated) {
  RunConfig cfg = sc.run;
  try {
    cfg.profile = buildProfile(sc.route, scaled(sc.limits, s));
  } catch (const RouteError&) {
    return false;
  }
  cfg.log_time_series = false;
  cfg.mission = MissionOptions{};  // the motion's limits: one route, not a shift
  cfg.variant = Variant::Extended;
  saturated = !(physics ? runPhysics(cfg) : runAnalytic(cfg)).saturation.empty();
  return true;
}

bool feasible(const Scenario& sc, double s) {
  bool saturated = true;
  return runAt(sc, s, false, saturated) && !saturated;
}

}  // namespace

Feasibility findFeasibility(const Scenario& sc) {
  Feasibility f;
  f.saturates_as_given = !feasible(sc, 1.0);
  double lo = kMinScale, hi = kMaxScale;
  if (feasible(sc, hi)) {
    lo = hi;
    f.bounded = false;
  } else if (!feasible(sc, lo)) {
    f.max_scale = 0;
    return f;
  } else {
    for (int k = 0; k < kBisections; ++k) {
      const double mid = 0.5 * (lo + hi);
      (feasible(sc, mid) ? lo : hi) = mid;
    }
  }
  f.max_scale = lo;
  f.limits_at_max = scaled(sc.limits, lo);
  bool saturated = false;
  runAt(sc, lo, true, saturated);
  f.physics_saturates_at_max = saturated;
  return f;
}

}  // namespace amr
