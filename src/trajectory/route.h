// A route of waypoints becomes a commanded profile under motion limits, in two strategies:
//  - Sharp: drive each leg from rest to rest, stop, rotate in place to the next leg, drive on.
//  - Smooth: no stop. Each corner is turned at constant speed v_c = min(v_max, ω_max·r_c) with ω
//    ramped at α_max up to v_c/r_c and back (clothoid-arc-clothoid); the legs are shortened by
//    the corner's tangent length so the path is tangent to both legs.
// The robot starts at the first waypoint facing along the first leg (or at its heading, or at the
// route's start heading, when given: it then turns in place to the leg), and ends at rest on the
// last. A leg may be driven backwards (a VDA 5050 edge with orientation pi): the robot faces away
// from the leg's direction and drives in reverse. A route of one waypoint is a turn in place (from
// the start heading to the waypoint's) and its actions. A route read from a file may add, per leg,
// its own speed limits under the scenario's, and per waypoint a heading the robot must hold there
// (a VDA 5050 node's theta):
//  - Sharp: the robot stops at every waypoint anyway, so it turns in place to the heading, then
//    to the next leg (one turn when the heading is either leg's); at the first waypoint it starts
//    at the heading, at the last it turns to it after stopping.
//  - Smooth: the first and last are as sharp; an interior waypoint is passed without stopping, so
//    its heading must lie on the corner's sweep from one leg's heading to the next (the robot
//    holds it as it rounds the waypoint); any other heading is refused (use sharp), and so are a
//    change of driving direction and a blocking action there (the robot would have to stop).
// Actions at a waypoint (a VDA 5050 node's) hold the robot at rest there, after it has turned to
// the waypoint's heading: the HARD ones one after another, the SOFT ones side by side (VDA 5050
// 2.0, blockingType); NONE actions run while it drives on and take no time of the route.
#pragma once

#include <Eigen/Core>
#include <limits>
#include <map>
#include <optional>
#include <set>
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

// One leg's own limits (waypoint i to i + 1), under the scenario's MotionLimits.
struct LegLimits {
  double v_max_m_s = std::numeric_limits<double>::infinity();
  // Smooth only: the yaw rate of the corners that turn on this leg (the sharp strategy turns on
  // the waypoints, never on a leg).
  double w_max_rad_s = std::numeric_limits<double>::infinity();
  bool rotation_allowed = true;  // false: no corner may turn on it (smooth refuses)
  bool backwards = false;        // driven in reverse: the robot faces against the leg
};

// The heading the robot must hold at a waypoint, within a tolerance.
struct WaypointHeading {
  double theta_rad = 0;      // about +z from +x
  double tolerance_rad = 0;  // matches a leg's heading (no extra turn) within this
};

enum class ActionBlocking { None, Soft, Hard };

// An action the robot performs at a waypoint, and how long it takes there.
struct RouteAction {
  std::size_t waypoint = 0;
  std::string type;  // VDA 5050 actionType: pick, drop, ... (the key of its duration)
  std::string id;    // actionId
  ActionBlocking blocking = ActionBlocking::Hard;
  double duration_s = 0;  // at rest (None: while driving, not counted)
};

// Which point of the robot follows the route (trajectory/route_plan.h): the base link's origin, or
// the point it pivots about turning in place (its loaded axle when the CoM is off the midline).
enum class ReferencePoint { BaseFrame, Pivot };
const char* referencePointName(ReferencePoint r);

struct Route {
  std::vector<Eigen::Vector2d> waypoints_m;  // world frame
  Strategy strategy = Strategy::Sharp;
  ReferencePoint reference_point = ReferencePoint::BaseFrame;
  // The plan moves the waypoints inward by the slide the model predicts (route_plan.h).
  bool allow_for_slide = false;
  double corner_radius_m = 0.1;  // Smooth only: radius of the circular middle of each corner
  std::vector<LegLimits> legs;   // empty, or one per leg
  std::vector<std::optional<WaypointHeading>> headings;  // empty, or one per waypoint
  std::optional<double> start_heading_rad;  // the robot's heading before the route [rad]
  std::vector<RouteAction> actions;         // in the order they are performed
  std::string source_file;                  // the file the route was read from; empty: the scenario
  std::vector<std::string> notes;  // what that file held that the route does not use, and why
};

// Thrown for a route the limits cannot drive (too-short leg for a corner, U-turn when smooth).
// `waypoint` is the waypoint it concerns (a leg's start for a leg), or -1.
struct RouteError : std::invalid_argument {
  explicit RouteError(const std::string& what, int waypoint_index = -1)
      : std::invalid_argument(what), waypoint(waypoint_index) {}
  int waypoint;
};

Profile buildProfile(const Route& route, const MotionLimits& limits);
// The heading the robot starts with: the route's start heading, else the first waypoint's, else
// facing along the first leg (against it when the leg is driven backwards); 0 for a single
// waypoint with none given.
double startHeading(const Route& route);
// The heading the robot ends with, at rest on the last waypoint.
double endHeading(const Route& route);
// When each of a waypoint's actions runs, in seconds from the moment the robot stands there with
// its heading, as VDA 5050's blockingType says, in list order: a HARD action is the only one
// running (it waits for those before it, and those after it for it); SOFT and NONE actions run
// side by side between HARD ones. The robot stands until the HARD and SOFT ones have ended; NONE
// actions go on while it drives.
struct ActionSlot {
  std::size_t action;     // index in route.actions
  double start_s, end_s;  // [s] from the dwell's start
};
std::vector<ActionSlot> actionSchedule(const Route& route, std::size_t waypoint);
// How long the robot stands at a waypoint for its actions [s]: the end of its blocking ones.
double dwellAt(const Route& route, std::size_t waypoint);
// Each action's duration_s from its type's (route.action_durations_s); returns the types of
// blocking actions given none (they take 0 s).
std::set<std::string> setActionDurations(const std::map<std::string, double>& by_type_s,
                                         std::vector<RouteAction>& actions);
// The note for one of those types: it takes 0 s, and the scenario key that gives it time.
std::string timelessActionNote(const std::string& type);

}  // namespace amr
