#include "trajectory/route.h"

#include <cmath>

#include "trajectory/trapezoid.h"

namespace amr {

const char* strategyName(Strategy s) { return s == Strategy::Sharp ? "sharp" : "smooth"; }

namespace {

constexpr double kPi = 3.14159265358979323846;
// Collinear legs need no corner; a smooth corner this close to a U-turn has no finite tangent.
constexpr double kStraightTurn_rad = 1e-9;
constexpr double kMaxSmoothTurn_rad = 175.0 * kPi / 180.0;

double wrap(double a) { return std::atan2(std::sin(a), std::cos(a)); }

void appendTrapezoid(Profile& p, const std::vector<TrapezoidPhase>& phases, bool rotate,
                     double sign) {
  for (const auto& ph : phases) {
    if (rotate)
      p.append(ph.duration_s, 0.0, 0.0, sign * ph.v0, sign * ph.a);
    else
      p.append(ph.duration_s, ph.v0, ph.a, 0.0, 0.0);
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

Profile buildProfile(const Route& route, const MotionLimits& lim) {
  const auto& W = route.waypoints_m;
  if (W.size() < 2) throw RouteError("a route needs at least 2 waypoints");
  std::vector<double> len, heading;
  for (size_t i = 0; i + 1 < W.size(); ++i) {
    const Eigen::Vector2d d = W[i + 1] - W[i];
    if (d.norm() < 1e-9)
      throw RouteError("waypoints " + std::to_string(i) + " and " + std::to_string(i + 1) +
                       " coincide");
    len.push_back(d.norm());
    heading.push_back(std::atan2(d.y(), d.x()));
  }
  Profile p;
  p.addEvent("start");
  const size_t legs = len.size();

  if (route.strategy == Strategy::Sharp) {
    for (size_t i = 0; i < legs; ++i) {
      if (i > 0) {
        const double turn = wrap(heading[i] - heading[i - 1]);
        if (std::abs(turn) > kStraightTurn_rad) {
          p.addEvent("corner " + std::to_string(i));
          appendTrapezoid(p, trapezoid(std::abs(turn), 0, 0, lim.w_max_rad_s, lim.alpha_max_rad_s2),
                          true, turn > 0 ? 1.0 : -1.0);
        }
      }
      appendTrapezoid(p, trapezoid(len[i], 0, 0, lim.v_max_m_s, lim.a_max_m_s2), false, 1.0);
    }
    p.addEvent("end");
    return p;
  }

  // Smooth: a corner at every interior waypoint that turns, all at the same corner speed.
  const double v_c = std::min(lim.v_max_m_s, lim.w_max_rad_s * route.corner_radius_m);
  std::vector<Corner> corners(legs + 1);  // corners[i] at waypoint i (0 and legs unused)
  std::vector<double> turn(legs + 1, 0.0);
  for (size_t i = 1; i < legs; ++i) {
    turn[i] = wrap(heading[i] - heading[i - 1]);
    if (std::abs(turn[i]) <= kStraightTurn_rad) continue;
    if (std::abs(turn[i]) > kMaxSmoothTurn_rad)
      throw RouteError("waypoint " + std::to_string(i) +
                       " turns back by more than 175 degrees: "
                       "a smooth corner cannot do that; use the sharp strategy");
    corners[i] = planCorner(turn[i], v_c, route.corner_radius_m, lim);
  }
  for (size_t i = 0; i < legs; ++i) {
    const bool corner_in = i > 0 && corners[i].v > 0,
               corner_out = i + 1 < legs && corners[i + 1].v > 0;
    if (corner_in) {
      p.addEvent("corner " + std::to_string(i));
      const Corner& c = corners[i];
      const double s = turn[i] > 0 ? 1.0 : -1.0;
      p.append(c.t_ramp, c.v, 0.0, 0.0, s * lim.alpha_max_rad_s2);
      p.append(c.t_hold, c.v, 0.0, s * c.w_peak, 0.0);
      p.append(c.t_ramp, c.v, 0.0, s * c.w_peak, -s * lim.alpha_max_rad_s2);
    }
    // Every interior waypoint is passed at the corner speed; the route starts and ends at rest.
    const double v_in = i == 0 ? 0.0 : v_c;
    const double v_out = i + 1 < legs ? v_c : 0.0;
    const double straight = len[i] - (corner_in ? corners[i].tangent_m : 0.0) -
                            (corner_out ? corners[i + 1].tangent_m : 0.0);
    if (straight < 0)
      throw RouteError("leg " + std::to_string(i) + " (" + std::to_string(len[i]) +
                       " m) is shorter than its corners' tangent lengths: lower corner_radius_m");
    auto phases = trapezoid(straight, v_in, v_out, lim.v_max_m_s, lim.a_max_m_s2);
    if (phases.empty() && straight > 0)
      throw RouteError("leg " + std::to_string(i) + " is too short to change speed between " +
                       std::to_string(v_in) + " and " + std::to_string(v_out) +
                       " m/s at a_max: lower the corner speed or raise a_max");
    appendTrapezoid(p, phases, false, 1.0);
  }
  p.addEvent("end");
  return p;
}

}  // namespace amr
