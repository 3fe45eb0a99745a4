// Can the motors drive this profile, and how much faster could they? The motion limits (v, a, ω,
// α) are scaled together by s, and the largest s is found by bisection at which the route still
// builds, motor sizing passes (sizing/motor_sizing.h: what `run` refuses before it runs), the
// floor's friction can carry what the route asks (results/traction_check.h) and the extended
// analytic model's run keeps every motor inside its voltage and current limits (bar a momentary
// touch the route does not see, results/run_verdict.h); that scale is then checked once with
// contact physics.
//
// characterize publishes limits (report/diff_drive_yaml.h), and only ones contact physics follows:
// physicsFollowed lowers the scale until the physics run of the route has no warning (no
// saturation, goal reached), and a skidpad circle that saturated caps it (the limits must not
// take in a motion characterize itself saw the motors fail at).
#pragma once

#include <string>

#include "run/skidpad.h"
#include "scenario/scenario.h"

namespace amr {

struct Feasibility {
  bool saturates_as_given = false;  // extended model, the scenario's own limits
  double max_scale = 0;             // largest s in [kMinScale, kMaxScale] that passes the checks
  MotionLimits limits_at_max;
  bool physics_saturates_at_max = false;
  // The first warning kind of the physics run at max_scale ("motor_saturation", "goal_missed",
  // ...), "" when physics followed the route there.
  std::string physics_failure;
  bool bounded = true;  // false: no check failed even at kMaxScale
  // What stops the scale above max_scale (or below kMinScale when max_scale is 0): "the motors
  // (extended model)", "motor sizing", "the floor's friction", "contact physics (...)", "the
  // skidpad circle of ... m, which saturated", "the route" (it does not build).
  std::string bound_by;
};

constexpr double kMinScale = 0.05, kMaxScale = 6.0;
constexpr int kBisections = 12;  // s to 0.1 % of the range

// The scales at and above `cap` fail with `cap_reason` (a saturated skidpad circle).
Feasibility findFeasibility(const Scenario& sc, double cap = kMaxScale * 2,
                            const std::string& cap_reason = "");
// The same search on the model's checks alone, without the physics run at max_scale
// (physics_failure stays ""): what `init` sizes a scenario by, a fraction of a second.
Feasibility modelFeasibility(const Scenario& sc, double cap = kMaxScale * 2,
                             const std::string& cap_reason = "");
// The physics run of the route at scale s: its first warning's kind, "" when it did what was
// asked; `saturated`: a motor reached a limit.
std::string physicsFailure(const Scenario& sc, double s, bool& saturated);

// Physics descent: each step down multiplies s by kPhysicsStep until a physics run of the route
// has no warning, then kPhysicsBisections bisections between that and the last that failed; the
// physics runs are the route's at a few scales (characterize's cost: seconds each).
constexpr double kPhysicsStep = 0.8;
constexpr int kPhysicsBisections = 3;  // to 2.8 % of s
Feasibility physicsFollowed(const Scenario& sc, Feasibility f);

// The largest scale of sc.limits that keeps every saturated circle of `r` outside the limits (the
// scale at which its commanded v and ω both come within them); `reason` names the circle. 2 ×
// kMaxScale (no cap) when none saturated.
double saturatedCircleCap(const SkidpadResult& r, const MotionLimits& limits, std::string& reason);

}  // namespace amr
