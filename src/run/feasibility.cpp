#include "run/feasibility.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "loop/analytic_backend.h"
#include "physics/physics_backend.h"
#include "results/run_verdict.h"
#include "results/traction_check.h"
#include "sizing/motor_sizing.h"

namespace amr {
namespace {

MotionLimits scaled(const MotionLimits& l, double s) {
  return {l.v_max_m_s * s, l.a_max_m_s2 * s, l.w_max_rad_s * s, l.alpha_max_rad_s2 * s};
}

// The route at scale s as one run without a time series; false when it cannot be built.
bool configAt(const Scenario& sc, double s, RunConfig& cfg) {
  cfg = sc.run;
  try {
    cfg.profile = buildProfile(sc.route, scaled(sc.limits, s));
  } catch (const RouteError&) {
    return false;
  }
  cfg.log_time_series = false;
  cfg.mission = MissionOptions{};  // the motion's limits: one route, not a shift
  cfg.variant = Variant::Extended;
  return true;
}

struct Checker {
  const Scenario& sc;
  double cap;
  const std::string& cap_reason;

  // "" when the scale passes the model's checks, else what stops it.
  std::string failure(double s) const {
    if (s >= cap) return cap_reason;
    RunConfig cfg;
    if (!configAt(sc, s, cfg)) return "the route (it does not build at these limits)";
    if (sizeMotors(cfg).undersized()) return "motor sizing";
    const AnalyticParams p = lumpedAnalytic(cfg, Variant::Extended);
    if (checkTraction(p, cfg.profile, cfg.start, cfg.dt_s).exceeded()) {
      const TractionLimits l = tractionLimits(p);
      char b[160];
      std::snprintf(b, sizeof b,
                    "the floor's friction (mu*g = %.3g m/s2, mu*m*g*b/Iz = %.3g rad/s2)",
                    l.accel_m_s2, l.yaw_accel_rad_s2);
      return b;
    }
    if (saturationCost(cfg, runAnalytic(cfg)).seen()) return "the motors (extended model)";
    return "";
  }
};

void setScale(const Scenario& sc, double s, Feasibility& f) {
  f.max_scale = s;
  f.limits_at_max = scaled(sc.limits, s);
}

}  // namespace

std::string physicsFailure(const Scenario& sc, double s, bool& saturated) {
  RunConfig cfg;
  saturated = false;
  if (!configAt(sc, s, cfg)) return "route";
  const BackendResult r = runPhysics(cfg);
  saturated = saturationCost(cfg, r).seen();  // a momentary touch is no failure (run_verdict.h)
  return r.warnings.empty() ? "" : r.warnings.front().kind;
}

Feasibility findFeasibility(const Scenario& sc, double cap, const std::string& cap_reason) {
  Feasibility f = modelFeasibility(sc, cap, cap_reason);
  if (f.max_scale > 0)
    f.physics_failure = physicsFailure(sc, f.max_scale, f.physics_saturates_at_max);
  return f;
}

Feasibility modelFeasibility(const Scenario& sc, double cap, const std::string& cap_reason) {
  const Checker check{sc, cap, cap_reason};
  Feasibility f;
  f.saturates_as_given = !check.failure(1.0).empty();
  double lo = kMinScale, hi = kMaxScale;
  if (check.failure(hi).empty()) {
    lo = hi;
    f.bounded = false;
  } else if (const std::string why = check.failure(lo); !why.empty()) {
    f.max_scale = 0;
    f.bound_by = why;
    return f;
  } else {
    for (int k = 0; k < kBisections; ++k) {
      const double mid = 0.5 * (lo + hi);
      (check.failure(mid).empty() ? lo : hi) = mid;
    }
    f.bound_by = check.failure(hi);
  }
  setScale(sc, lo, f);
  return f;
}

Feasibility physicsFollowed(const Scenario& sc, Feasibility f) {
  if (f.max_scale <= 0 || f.physics_failure.empty()) return f;
  const std::string failure = f.physics_failure;
  double fail = f.max_scale, pass = 0;
  bool saturated = false;
  for (double s = fail * kPhysicsStep; s >= kMinScale; s *= kPhysicsStep) {
    if (physicsFailure(sc, s, saturated).empty()) {
      pass = s;
      break;
    }
    fail = s;
  }
  char why[160];
  f.bounded = true;
  if (pass == 0) {
    f.max_scale = 0;
    std::snprintf(why, sizeof why, "contact physics (%s at every scale down to %.3g x)",
                  failure.c_str(), kMinScale);
    f.bound_by = why;
    return f;
  }
  for (int k = 0; k < kPhysicsBisections; ++k) {
    const double mid = 0.5 * (pass + fail);
    (physicsFailure(sc, mid, saturated).empty() ? pass : fail) = mid;
  }
  std::snprintf(why, sizeof why,
                "contact physics (%s at %.3g x; the model's checks pass to %.3g x)",
                failure.c_str(), fail, f.max_scale);
  f.bound_by = why;
  setScale(sc, pass, f);
  f.physics_failure = "";
  f.physics_saturates_at_max = false;
  return f;
}

double saturatedCircleCap(const SkidpadResult& r, const MotionLimits& limits, std::string& reason) {
  double cap = 2 * kMaxScale;
  for (const SkidpadCircle& c : r.circles) {
    if (!c.saturated) continue;
    // Inside the limits at s when both v_cmd <= s·v_max and ω_cmd <= s·ω_max.
    const auto share = [](double x, double limit) { return limit > 0 ? std::abs(x) / limit : 0.0; };
    const double at =
        std::max(share(c.v_cmd_m_s, limits.v_max_m_s), share(c.w_cmd_rad_s, limits.w_max_rad_s));
    if (at >= cap) continue;
    cap = at;
    char b[160];
    std::snprintf(b, sizeof b,
                  c.radius_m > 0 ? "the skidpad circle of %.3g m, which saturated"
                                 : "the in-place skidpad circle, which saturated",
                  c.radius_m);
    reason = b;
  }
  return cap;
}

}  // namespace amr
