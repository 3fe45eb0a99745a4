#include "trajectory/mission_profile.h"

#include <algorithm>
#include <cmath>

#include "common/angles.h"
#include "trajectory/trapezoid.h"

namespace amr {

namespace {
constexpr double kSameHeading_rad = 1e-9;
constexpr double kSamePoint_m = 1e-9;

// Turns in place by `turn` [rad] under the yaw limits, from rest to rest.
void turn(Profile& p, double turn_rad, const MotionLimits& lim, const std::string& label) {
  if (std::abs(turn_rad) <= kSameHeading_rad) return;
  p.addEvent(label);
  const double sign = turn_rad > 0 ? 1.0 : -1.0;
  for (const auto& ph : trapezoid(std::abs(turn_rad), 0, 0, lim.w_max_rad_s, lim.alpha_max_rad_s2))
    p.append(ph.duration_s, 0.0, 0.0, sign * ph.v0, sign * ph.a);
}

// Appends q after p's end, its events labelled with `prefix`.
void extend(Profile& p, const Profile& q, const std::string& prefix) {
  size_t e = 0;
  const auto& events = q.events();
  for (const ProfilePiece& k : q.pieces()) {
    for (; e < events.size() && events[e].t_s <= k.t0_s; ++e) p.addEvent(prefix + events[e].label);
    p.append(k.duration_s, k.v0_m_s, k.a_m_s2, k.w0_rad_s, k.alpha_rad_s2);
  }
  for (; e < events.size(); ++e) p.addEvent(prefix + events[e].label);
}

// The route driven back: its waypoints, legs and headings reversed, each leg in the direction it
// was driven out; its actions were done on the way out.
Route reversed(const Route& route) {
  Route back = route;
  std::reverse(back.waypoints_m.begin(), back.waypoints_m.end());
  std::reverse(back.legs.begin(), back.legs.end());
  std::reverse(back.headings.begin(), back.headings.end());
  back.start_heading_rad.reset();
  back.actions.clear();
  return back;
}
}  // namespace

Profile missionProfile(const Route& route, const MotionLimits& lim) {
  const auto& W = route.waypoints_m;
  Profile p = buildProfile(route, lim);
  double heading = endHeading(route);
  if ((W.back() - W.front()).norm() > kSamePoint_m) {
    const Route back = reversed(route);
    turn(p, wrapAngle(startHeading(back) - heading), lim, "turn back");
    extend(p, buildProfile(back, lim), "back: ");
    heading = endHeading(back);
  }
  turn(p, wrapAngle(startHeading(route) - heading), lim, "turn to the start heading");
  p.addEvent("mission end");
  return p;
}

}  // namespace amr
