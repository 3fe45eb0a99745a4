// A route of waypoints becomes a commanded profile under motion limits, in two strategies:
//  - Sharp: drive each leg from rest to rest, stop, rotate in place to the next leg, drive on.
//  - Smooth: no stop. Each corner is turned at constant speed v_c = min(v_max, ω_max·r_c) with ω
//    ramped at α_max up to v_c/r_c and back (clothoid-arc-clothoid); the legs are shortened by
//    the corner's tangent length so the path is tangent to both legs.
// The robot starts at the first waypoint facing the second, and ends at rest on the last.
#pragma once

#include <Eigen/Core>
#include <stdexcept>
#include <string>
#include <vector>

#include "trajectory/profile.h"

namespace amr {

enum class Strategy { Sharp, Smooth };
const char* strategyName(Strategy s);

struct MotionLimits {
  double v_max_m_s = 0.3;
  double a_max_m_s2 = 0.5;
  double w_max_rad_s = 2.7;
  double alpha_max_rad_s2 = 6.0;
};

struct Route {
  std::vector<Eigen::Vector2d> waypoints_m;  // world frame
  Strategy strategy = Strategy::Sharp;
  double corner_radius_m = 0.1;  // Smooth only: radius of the circular middle of each corner
};

// Thrown for a route the limits cannot drive (too-short leg for a corner, U-turn when smooth).
struct RouteError : std::invalid_argument {
  using std::invalid_argument::invalid_argument;
};

Profile buildProfile(const Route& route, const MotionLimits& limits);

}  // namespace amr
