#include "trajectory/route_plan.h"

#include <cmath>

#include "analytic/skid_solution.h"
#include "common/angles.h"

namespace amr {
namespace {
// The waypoints settle when an iteration moves none by more than this [m]: far below the goal
// tolerance (0.14 m on the default robot) and the 0.1 mm the slide changes between iterations
// (the leg lengths change the time between corners, not the corners).
constexpr double kSettled_m = 1e-6;
constexpr int kMaxIterations = 8;
// Legs this close to collinear have no crossing: the waypoint keeps the later leg's line.
constexpr double kParallel = 1e-9;

using Vec2 = Eigen::Vector2d;
double cross(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }
Vec2 along(double heading) { return {std::cos(heading), std::sin(heading)}; }

// The pivot's icr_x ahead of the base frame [m] (the base frame on the wheel-centre midpoint).
double pivotAhead_m(const AnalyticParams& p) {
  return p.variant == Variant::Extended ? coefficients(p).icr_x_m : 0.0;
}

// The lateral velocity the plan expects of the base frame at each step k·dt of the profile [m/s].
std::vector<double> expectedLateral(const Profile& profile, const Pose2& start,
                                    const AnalyticParams& p, bool slide, double dt) {
  const AnalyticCoeffs c = coefficients(p);
  const long n = std::lround(profile.duration() / dt);
  std::vector<double> vy(static_cast<size_t>(n) + 1, 0.0);
  const SkidSolver solver(p, kSlipRegularisation_m_s);
  SideSlip slip;
  PoseIntegrator heading(start);  // the plan's heading: a slope's pull
  for (long k = 0; k <= n; ++k) {
    const Command cmd = profile.sample(static_cast<double>(k) * dt);
    if (slide)
      slip = solver
                 .solve(cmd.v_m_s, cmd.w_rad_s, cmd.dv_m_s2, cmd.dw_rad_s2,
                        heading.pose().theta_rad, &slip, dt)
                 .slip;
    vy[k] = slide ? slip.v_lateral_m_s : -turnFigures(c, cmd.w_rad_s).icr_x_m * cmd.w_rad_s;
    heading.step(cmd.v_m_s, cmd.w_rad_s, dt);
  }
  return vy;
}

// The end time of each leg's straight part: the runs of pieces that drive without turning.
std::vector<double> straightEnds(const Profile& profile) {
  std::vector<double> ends;
  bool in_run = false;
  for (const ProfilePiece& q : profile.pieces()) {
    const bool straight =
        q.w0_rad_s == 0 && q.alpha_rad_s2 == 0 && (q.v0_m_s != 0 || q.a_m_s2 != 0);
    if (straight && in_run) ends.back() = q.t0_s + q.duration_s;
    if (straight && !in_run) ends.push_back(q.t0_s + q.duration_s);
    in_run = straight;
  }
  return ends;
}

double legHeadingOf(const Route& r, size_t leg) {
  const Vec2 d = r.waypoints_m[leg + 1] - r.waypoints_m[leg];
  const bool back = !r.legs.empty() && r.legs[leg].backwards;
  return wrapAngle(std::atan2(d.y(), d.x()) + (back ? kPi : 0.0));
}
}  // namespace

bool needsPlan(const Route& route, const AnalyticParams& extended) {
  return route.allow_for_slide || route.reference_point == ReferencePoint::Pivot ||
         ((extended.com_x_m != 0 || extended.com_y_m != 0) && pivotAhead_m(extended) != 0);
}

PlannedRoute planRoute(const Route& route, const MotionLimits& limits, const AnalyticParams& p,
                       double dt) {
  const auto& W = route.waypoints_m;
  const size_t legs = W.size() - 1;
  // The base frame's target lines: the route's legs, moved back from the pivot to the base frame
  // when the pivot follows the route.
  const double ahead = route.reference_point == ReferencePoint::Pivot ? pivotAhead_m(p) : 0.0;
  std::vector<Vec2> dir(legs), target(legs);
  for (size_t k = 0; k < legs; ++k) {
    dir[k] = along(legHeadingOf(route, k));
    target[k] = W[k] - ahead * dir[k];
  }
  const double theta0 = startHeading(route);
  const Vec2 start = W[0] - ahead * along(theta0);
  PlannedRoute out;
  out.start = {start.x(), start.y(), theta0};
  Route driven = route;
  driven.start_heading_rad = theta0;  // the robot's, whichever way the moved first leg points
  for (int it = 0;; ++it) {
    out.profile = buildProfile(driven, limits);
    if (legs == 0) break;  // a turn in place: nothing to move
    const std::vector<double> vy =
        expectedLateral(out.profile, out.start, p, route.allow_for_slide, dt);
    out.profile.setLateral(dt, vy);
    const std::vector<double> ends = straightEnds(out.profile);
    if (ends.size() != legs)
      throw RouteError(
          "the plan that allows for the robot's sideways motion takes it on each "
          "leg's straight part, and " +
          std::to_string(legs - std::min(legs, ends.size())) +
          " leg(s) have none: lower corner_radius_m");
    // The sideways motion expected by each leg's end: the commanded pose with and without it.
    std::vector<Vec2> moved(legs);
    PoseIntegrator with(out.start), without(out.start);
    ProfileCursor cursor(out.profile);
    const long n = std::lround(out.profile.duration() / dt);
    size_t leg = 0;
    for (long s = 0; s < n && leg < legs; ++s) {
      const Command c = cursor.at((static_cast<double>(s) + 0.5) * dt);
      with.step(c.v_m_s, c.w_rad_s, dt, c.vy_m_s);
      without.step(c.v_m_s, c.w_rad_s, dt);
      while (leg < legs && (static_cast<double>(s) + 1) * dt >= ends[leg] - 0.5 * dt) {
        moved[leg++] =
            Vec2(with.pose().x_m - without.pose().x_m, with.pose().y_m - without.pose().y_m);
      }
    }
    // Each leg's commanded line: the target moved back by the motion expected by its end; the
    // first leg's from the start.
    auto line = [&](size_t k) -> Vec2 { return k == 0 ? start : Vec2(target[k] - moved[k]); };
    std::vector<Vec2> next = driven.waypoints_m;
    next[0] = start;
    for (size_t k = 1; k < legs; ++k) {
      const Vec2 a = line(k - 1), b = line(k);
      const double den = cross(dir[k - 1], dir[k]);
      next[k] = std::abs(den) < kParallel ? b : Vec2(a + cross(b - a, dir[k]) / den * dir[k - 1]);
    }
    next[legs] = W[legs] - ahead * dir[legs - 1] - moved[legs - 1];
    out.expected_end_offset_m = moved[legs - 1].norm();
    double change = 0;
    for (size_t k = 0; k <= legs; ++k)
      change = std::max(change, (next[k] - driven.waypoints_m[k]).norm());
    if (change <= kSettled_m) break;
    if (it + 1 == kMaxIterations)
      throw RouteError(
          "the plan that allows for the robot's sideways motion did not settle: its "
          "waypoints moved " +
          std::to_string(change) + " m in the last of " + std::to_string(kMaxIterations) +
          " iterations");
    driven.waypoints_m = next;
  }
  out.commanded_waypoints_m = driven.waypoints_m;
  return out;
}

}  // namespace amr
