// A route planned for the robot the model says it is: the commanded (v, ω) of buildProfile on
// waypoints moved so that the route's reference point (route.h's ReferencePoint) follows the
// route although the robot moves sideways, in two ways the model predicts:
//  - it pivots off its base frame turning in place: a CoM off the axle midline loads one axle, and
//    the robot turns about it (icr_x ahead of the wheel-centre midpoint, analytic/dynamics.h), so
//    the base frame moves by icr_x·(R(θ) − R(θ + Δθ))·x̂ in each turn;
//  - (route.allow_for_slide) the chassis slides out of a tight corner under the centripetal load,
//    by the lateral velocity of the body's Coulomb solution along the plan (SkidSolver, the
//    lateral velocity a state, as the wheel-speed targets solve it).
// The plan's profile carries that lateral velocity (Profile::lateral), so the pose it commands
// (the goal, the pose tracker's reference) is where the robot is expected to be: on the route.
// Each leg's commanded line is the route's leg moved back by the sideways motion expected before
// the leg ends; a waypoint where the robot turns is the crossing of its two legs' lines, the last
// the route's less that motion. Where the robot turns in place at the first waypoint (a start
// heading off the first leg) it cannot have moved before, so its first leg keeps that turn's
// offset; a turn at the last waypoint (its heading) is not allowed for with reference_point
// base_frame (the robot would have to stop short across its leg).
#pragma once

#include "analytic/dynamics.h"
#include "analytic/kinematics.h"
#include "trajectory/route.h"

namespace amr {

struct PlannedRoute {
  Profile profile;
  Pose2 start;                                         // the base frame's
  std::vector<Eigen::Vector2d> commanded_waypoints_m;  // the base frame's, as driven by the command
  double expected_end_offset_m = 0;  // the lateral motion expected over the route [m]
};

// Whether the route needs more than buildProfile: a pivot off the base frame, the pivot as the
// reference point or the slide allowed for.
bool needsPlan(const Route& route, const AnalyticParams& extended);

// The plan on the extended model's parameters `extended` (icr_x, the Coulomb solution), its
// lateral velocity sampled at dt_s. Throws RouteError for a leg without a straight part (the
// offsets are taken there) or when moving the waypoints does not settle.
PlannedRoute planRoute(const Route& route, const MotionLimits& limits,
                       const AnalyticParams& extended, double dt_s);

}  // namespace amr
