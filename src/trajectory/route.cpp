#include "trajectory/route.h"

#include <algorithm>
#include <cmath>

#include "common/angles.h"
#include "common/units.h"
#include "trajectory/trapezoid.h"

namespace amr {

const char* strategyName(Strategy s) { return s == Strategy::Sharp ? "sharp" : "smooth"; }
const char* referencePointName(ReferencePoint r) {
  return r == ReferencePoint::BaseFrame ? "base_frame" : "pivot";
}

namespace {

// Collinear legs need no corner; a smooth corner this close to a U-turn has no finite tangent.
constexpr double kStraightTurn_rad = 1e-9;
constexpr double kMaxSmoothTurn_rad = degToRad(175.0);

// A trapezoid's phases: a turn in place (sign: its direction) or a straight drive (sign: -1 in
// reverse).
void appendTrapezoid(Profile& p, const std::vector<TrapezoidPhase>& phases, bool rotate,
                     double sign) {
  for (const auto& ph : phases) {
    if (rotate)
      p.append(ph.duration_s, 0.0, 0.0, sign * ph.v0, sign * ph.a);
    else
      p.append(ph.duration_s, sign * ph.v0, sign * ph.a, 0.0, 0.0);
  }
}

// A smooth corner at constant speed v turning by |turn|: ω ramps at α to ω_p, holds, ramps down.
struct Corner {
  double v = 0, w_peak = 0, t_ramp = 0, t_hold = 0, tangent_m = 0;
};

Corner planCorner(double turn, double v, double r, const MotionLimits& lim) {
  Corner c;
  c.v = v;
  const double A = std::abs(turn);
  c.w_peak = std::min(v / r, lim.w_max_rad_s);
  if (c.w_peak * c.w_peak / lim.alpha_max_rad_s2 > A)
    c.w_peak = std::sqrt(A * lim.alpha_max_rad_s2);
  c.t_ramp = c.w_peak / lim.alpha_max_rad_s2;
  c.t_hold = (A - c.w_peak * c.t_ramp) / c.w_peak;
  // Integrate the corner's path in its own frame (Simpson, fine enough for 1e-12 m), then the
  // symmetric tangent length d from the end point: Y = d·sin(turn).
  const int n = 4000;
  const double T = 2 * c.t_ramp + c.t_hold, h = T / n;
  auto heading = [&](double t) {
    if (t <= c.t_ramp) return 0.5 * lim.alpha_max_rad_s2 * t * t;
    if (t <= c.t_ramp + c.t_hold) return 0.5 * c.w_peak * c.t_ramp + c.w_peak * (t - c.t_ramp);
    const double u = T - t;
    return A - 0.5 * lim.alpha_max_rad_s2 * u * u;
  };
  double Y = 0;
  for (int k = 0; k <= n; ++k) {
    const double wgt = (k == 0 || k == n) ? 1 : (k % 2 ? 4 : 2);
    Y += wgt * v * std::sin(heading(k * h));
  }
  Y *= h / 3;
  c.tangent_m = Y / std::sin(A);
  return c;
}

}  // namespace

namespace {

LegLimits legLimits(const Route& r, size_t leg) {
  return r.legs.empty() ? LegLimits{} : r.legs[leg];
}
const std::optional<WaypointHeading>& headingAt(const Route& r, size_t waypoint) {
  static const std::optional<WaypointHeading> kFree;
  return r.headings.empty() ? kFree : r.headings[waypoint];
}
bool matches(const WaypointHeading& h, double heading) {
  return std::abs(wrapAngle(h.theta_rad - heading)) <= h.tolerance_rad;
}
std::string show(double x) { return std::to_string(x); }

// The robot's heading on a leg: along it, or against it when the leg is driven backwards.
double legHeading(const Route& r, size_t leg) {
  const Eigen::Vector2d d = r.waypoints_m.at(leg + 1) - r.waypoints_m[leg];
  const double along = std::atan2(d.y(), d.x());
  return legLimits(r, leg).backwards ? wrapAngle(along + kPi) : along;
}
double driveSign(const Route& r, size_t leg) { return legLimits(r, leg).backwards ? -1.0 : 1.0; }

}  // namespace

double startHeading(const Route& route) {
  if (route.start_heading_rad) return *route.start_heading_rad;
  const auto& h = headingAt(route, 0);
  if (route.waypoints_m.size() < 2) return h ? h->theta_rad : 0.0;
  const double first_leg = legHeading(route, 0);
  return h && !matches(*h, first_leg) ? h->theta_rad : first_leg;
}

double endHeading(const Route& route) {
  const size_t last = route.waypoints_m.size() - 1;
  const double arrive = last == 0 ? startHeading(route) : legHeading(route, last - 1);
  const auto& h = headingAt(route, last);
  return h && !matches(*h, arrive) ? h->theta_rad : arrive;
}

std::vector<ActionSlot> actionSchedule(const Route& route, size_t waypoint) {
  std::vector<ActionSlot> out;
  double group_start = 0, group_end = 0;  // the side-by-side actions since the last HARD one
  for (size_t k = 0; k < route.actions.size(); ++k) {
    const RouteAction& a = route.actions[k];
    if (a.waypoint != waypoint) continue;
    if (a.blocking == ActionBlocking::Hard) {
      out.push_back({k, group_end, group_end + a.duration_s});
      group_start = group_end = out.back().end_s;
    } else {
      out.push_back({k, group_start, group_start + a.duration_s});
      group_end = std::max(group_end, out.back().end_s);
    }
  }
  return out;
}

double dwellAt(const Route& route, size_t waypoint) {
  double end = 0;
  for (const ActionSlot& s : actionSchedule(route, waypoint))
    if (route.actions[s.action].blocking != ActionBlocking::None) end = std::max(end, s.end_s);
  return end;
}

std::set<std::string> setActionDurations(const std::map<std::string, double>& by_type_s,
                                         std::vector<RouteAction>& actions) {
  std::set<std::string> timeless;
  for (RouteAction& a : actions) {
    const auto it = by_type_s.find(a.type);
    if (it != by_type_s.end())
      a.duration_s = it->second;
    else if (a.blocking != ActionBlocking::None)
      timeless.insert(a.type);
  }
  return timeless;
}

std::string timelessActionNote(const std::string& type) {
  return "action '" + type +
         "' blocks the robot but is given no time: it takes 0 s here (set "
         "route.action_durations_s." +
         type + ")";
}

Profile buildProfile(const Route& route, const MotionLimits& lim) {
  const auto& W = route.waypoints_m;
  if (W.empty()) throw RouteError("a route needs at least 1 waypoint");
  if (!route.legs.empty() && route.legs.size() + 1 != W.size())
    throw RouteError("one set of leg limits per leg");
  if (!route.headings.empty() && route.headings.size() != W.size())
    throw RouteError("one heading (or none) per waypoint");
  for (const RouteAction& a : route.actions)
    if (a.waypoint >= W.size()) throw RouteError("an action at a waypoint the route does not have");
  std::vector<double> len, heading;
  for (size_t i = 0; i + 1 < W.size(); ++i) {
    const Eigen::Vector2d d = W[i + 1] - W[i];
    if (d.norm() < 1e-9)
      throw RouteError(
          "waypoints " + std::to_string(i) + " and " + std::to_string(i + 1) + " coincide",
          static_cast<int>(i + 1));
    len.push_back(d.norm());
    heading.push_back(legHeading(route, i));
  }
  Profile p;
  p.addEvent("start");
  const size_t legs = len.size();
  // A turn in place from one heading to another, at rest.
  const auto turnInPlace = [&](double from, double to, const std::string& label) {
    const double turn = wrapAngle(to - from);
    if (std::abs(turn) <= kStraightTurn_rad) return;
    p.addEvent(label);
    appendTrapezoid(p, trapezoid(std::abs(turn), 0, 0, lim.w_max_rad_s, lim.alpha_max_rad_s2), true,
                    turn > 0 ? 1.0 : -1.0);
  };
  // At rest on waypoint i, arrived with heading h: its heading (one turn when it is the next
  // leg's), its actions, then the turn to the next leg.
  const auto atRest = [&](size_t i, double h) {
    const auto& want = headingAt(route, i);
    const bool leaving = i < legs;
    if (want && !matches(*want, h) && !(leaving && matches(*want, heading[i]))) {
      turnInPlace(h, want->theta_rad, "heading at waypoint " + std::to_string(i));
      h = want->theta_rad;
    }
    if (const double dwell = dwellAt(route, i); dwell > 0) {
      p.addEvent("actions at waypoint " + std::to_string(i), static_cast<int>(i));
      p.append(dwell, 0.0, 0.0, 0.0, 0.0);
    }
    if (leaving)
      turnInPlace(h, heading[i], i == 0 ? "heading at waypoint 0" : "corner " + std::to_string(i));
  };
  const auto finish = [&] {
    atRest(legs, legs == 0 ? startHeading(route) : heading.back());
    p.addEvent("end");
    if (p.duration() <= 0)
      throw RouteError(
          "a route of one waypoint that neither turns nor acts: give its heading "
          "(theta) other than the start heading, or an action with a duration",
          0);
    return p;
  };
  if (legs == 0) return finish();
  atRest(0, startHeading(route));
  const auto legSpeed = [&](size_t i) {
    return std::min(lim.v_max_m_s, legLimits(route, i).v_max_m_s);
  };

  if (route.strategy == Strategy::Sharp) {
    for (size_t i = 0; i < legs; ++i) {
      if (i > 0) atRest(i, heading[i - 1]);
      appendTrapezoid(p, trapezoid(len[i], 0, 0, legSpeed(i), lim.a_max_m_s2), false,
                      driveSign(route, i));
    }
    return finish();
  }

  // Smooth: a corner at every interior waypoint that turns, each at the speed the limits of the
  // two legs it joins allow.
  std::vector<Corner> corners(legs + 1);  // corners[i] at waypoint i (0 and legs unused)
  std::vector<double> turn(legs + 1, 0.0), v_pass(legs + 1, 0.0);
  for (size_t i = 1; i < legs; ++i) {
    if (driveSign(route, i - 1) != driveSign(route, i))
      throw RouteError("the robot changes its driving direction at waypoint " + std::to_string(i) +
                           ", so it must stop there: use the sharp strategy",
                       static_cast<int>(i));
    if (dwellAt(route, i) > 0)
      throw RouteError("waypoint " + std::to_string(i) +
                           " has a blocking action, so the robot must stop there: use the sharp "
                           "strategy",
                       static_cast<int>(i));
    MotionLimits corner_lim = lim;
    corner_lim.w_max_rad_s = std::min(
        {lim.w_max_rad_s, legLimits(route, i - 1).w_max_rad_s, legLimits(route, i).w_max_rad_s});
    v_pass[i] =
        std::min({legSpeed(i - 1), legSpeed(i), corner_lim.w_max_rad_s * route.corner_radius_m});
    turn[i] = wrapAngle(heading[i] - heading[i - 1]);
    const auto& want = headingAt(route, i);
    const double swept = wrapAngle(want ? want->theta_rad - heading[i - 1] : 0.0);
    if (want && !matches(*want, heading[i - 1]) && !matches(*want, heading[i]) &&
        !(swept * turn[i] > 0 && std::abs(swept) <= std::abs(turn[i])))
      throw RouteError("the heading " + show(want->theta_rad) + " rad at waypoint " +
                           std::to_string(i) + " is not on the smooth corner's sweep from " +
                           show(heading[i - 1]) + " to " + show(heading[i]) +
                           " rad: a smooth corner does not stop to turn; use the sharp strategy",
                       static_cast<int>(i));
    if (std::abs(turn[i]) <= kStraightTurn_rad) continue;
    if (std::abs(turn[i]) > kMaxSmoothTurn_rad)
      throw RouteError("waypoint " + std::to_string(i) +
                           " turns back by more than 175 degrees: "
                           "a smooth corner cannot do that; use the sharp strategy",
                       static_cast<int>(i));
    for (size_t leg : {i - 1, i})
      if (!legLimits(route, leg).rotation_allowed)
        throw RouteError("leg " + std::to_string(leg) +
                             " allows no rotation, yet the smooth corner at waypoint " +
                             std::to_string(i) + " turns on it: use the sharp strategy",
                         static_cast<int>(leg));
    corners[i] = planCorner(turn[i], v_pass[i], route.corner_radius_m, corner_lim);
  }
  for (size_t i = 0; i < legs; ++i) {
    const double sign = driveSign(route, i);
    const bool corner_in = i > 0 && corners[i].v > 0,
               corner_out = i + 1 < legs && corners[i + 1].v > 0;
    if (corner_in) {
      p.addEvent("corner " + std::to_string(i));
      const Corner& c = corners[i];
      const double s = turn[i] > 0 ? 1.0 : -1.0;
      p.append(c.t_ramp, sign * c.v, 0.0, 0.0, s * lim.alpha_max_rad_s2);
      p.append(c.t_hold, sign * c.v, 0.0, s * c.w_peak, 0.0);
      p.append(c.t_ramp, sign * c.v, 0.0, s * c.w_peak, -s * lim.alpha_max_rad_s2);
    }
    // Every interior waypoint is passed at its corner speed; the route starts and ends at rest.
    const double v_in = i == 0 ? 0.0 : v_pass[i];
    const double v_out = i + 1 < legs ? v_pass[i + 1] : 0.0;
    const double straight = len[i] - (corner_in ? corners[i].tangent_m : 0.0) -
                            (corner_out ? corners[i + 1].tangent_m : 0.0);
    if (straight < 0)
      throw RouteError(
          "leg " + std::to_string(i) + " (" + std::to_string(len[i]) +
              " m) is shorter than its corners' tangent lengths: lower corner_radius_m",
          static_cast<int>(i));
    auto phases = trapezoid(straight, v_in, v_out, legSpeed(i), lim.a_max_m_s2);
    if (phases.empty() && straight > 0)
      throw RouteError("leg " + std::to_string(i) + " is too short to change speed between " +
                           std::to_string(v_in) + " and " + std::to_string(v_out) +
                           " m/s at a_max: lower the corner speed or raise a_max",
                       static_cast<int>(i));
    appendTrapezoid(p, phases, false, sign);
  }
  return finish();
}

}  // namespace amr
