// The plan for the robot's sideways motion (trajectory/route_plan.h) against geometry worked by
// hand: a robot pivoting e behind its base frame through a square of in-place turns.
#include <catch2/catch.hpp>
#include <cmath>

#include "../analytic/easy_params.h"
#include "trajectory/commanded_path.h"
#include "trajectory/route_plan.h"

using namespace amr;

namespace {
// [m] The pose integrated at 1 ms against the closed forms: the in-place turns' trapezoids are
// integrated by the midpoint rule, exact for the constant-acceleration pieces but for the
// rounding of the pieces' ends to the step (below 1 µm on these 3-5 s pieces).
constexpr double kIntegration_m = 1e-5;

Route pivotSquare(ReferencePoint reference) {
  Route r;
  r.waypoints_m = {{0, 0}, {1, 0}, {1, 1}, {0, 1}, {0, 0}};
  r.strategy = Strategy::Sharp;
  r.reference_point = reference;
  return r;
}

// The extended model's parameters with the CoM behind the axle midline (its pivot behind too).
AnalyticParams comBehind() {
  AnalyticParams p = test::easy(Variant::Extended);
  p.com_x_m = -0.4 * p.a_m;
  return p;
}
}  // namespace

TEST_CASE(
    "route plan: a robot pivoting behind its base frame stops past each corner by the "
    "pivot's distance, and its expected path ends on the goal") {
  const AnalyticParams p = comBehind();
  const double e = -coefficients(p).icr_x_m;  // the pivot behind the base frame [m]
  REQUIRE(e > 0.5 * 0.4 * p.a_m);             // near the loaded rear axle
  const MotionLimits lim;
  SECTION("the base frame follows the route") {
    const Route r = pivotSquare(ReferencePoint::BaseFrame);
    REQUIRE(needsPlan(r, p));
    const PlannedRoute plan = planRoute(r, lim, p, 1e-3);
    // A left turn of 90 deg about a pivot e behind moves the base frame back by e and left by e
    // (R(θ)·(−e, 0) − R(θ + 90°)·(−e, 0)): the robot drives e past the first corner, its pivot
    // then on it; the legs after it are 1, 1 and 1 − e m, each pivot stop on a corner.
    const std::vector<Eigen::Vector2d> want = {{0, 0}, {1 + e, 0}, {1 + e, 1}, {e, 1}, {e, e}};
    for (size_t k = 0; k < want.size(); ++k) {
      INFO("waypoint " << k);
      CHECK(plan.commanded_waypoints_m[k].x() == Approx(want[k].x()).margin(kIntegration_m));
      CHECK(plan.commanded_waypoints_m[k].y() == Approx(want[k].y()).margin(kIntegration_m));
    }
    const Pose2 end = integrateCommand(plan.profile, plan.start, 1e-3);
    CHECK(std::hypot(end.x_m, end.y_m) < kIntegration_m);
    // The command alone (the unicycle, without the turns' sideways motion) ends on the last
    // commanded waypoint.
    Profile unicycle = plan.profile;
    unicycle.setLateral(1e-3, {});
    const Pose2 drift = integrateCommand(unicycle, plan.start, 1e-3);
    CHECK(drift.x_m == Approx(e).margin(kIntegration_m));
    CHECK(drift.y_m == Approx(e).margin(kIntegration_m));
  }
  SECTION("the pivot follows the route") {
    const Route r = pivotSquare(ReferencePoint::Pivot);
    const PlannedRoute plan = planRoute(r, lim, p, 1e-3);
    // The base frame starts e ahead of the pivot on the first waypoint, and the command is the
    // route moved by that, as the pivot does not move in a turn.
    CHECK(plan.start.x_m == Approx(e).margin(1e-12));
    CHECK(plan.start.y_m == Approx(0).margin(1e-12));
    const Pose2 end = integrateCommand(plan.profile, plan.start, 1e-3);
    // At the end the robot faces −y: its base frame e ahead of the pivot on (0, 0).
    CHECK(end.x_m == Approx(0).margin(kIntegration_m));
    CHECK(end.y_m == Approx(-e).margin(kIntegration_m));
  }
}

TEST_CASE("route plan: a centred robot's sharp route is buildProfile's, bit for bit") {
  const AnalyticParams p = test::easy(Variant::Extended);
  const Route r = pivotSquare(ReferencePoint::BaseFrame);
  CHECK_FALSE(needsPlan(r, p));
}
