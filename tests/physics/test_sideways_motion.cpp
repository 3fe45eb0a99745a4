// Where an open-loop robot ends when it moves sideways: the chassis sliding out of a tight corner
// and a robot pivoting off its base frame in a turn in place, the extended model (its pose moved
// by the lateral velocity of its Coulomb solution, loop/analytic_plant.h) against Bullet, and
// the plans that allow for them (trajectory/route_plan.h).
#include <catch2/catch.hpp>
#include <cmath>

#include "loop/analytic_backend.h"
#include "maneuvers.h"
#include "physics/physics_backend.h"
#include "scenario/scenario.h"

using namespace amr;

namespace {
double apart_m(const Pose2& a, const Pose2& b) { return std::hypot(a.x_m - b.x_m, a.y_m - b.y_m); }

// [m] The extended model's end against Bullet's after one tight corner (r = 0.12 m at 0.3 m/s):
// the slide itself differs by 4 % (81.9 against 78.8 mm over the smooth route's first corner,
// 3.1 mm), and the heading through the corner by 0.14-0.25 deg (tests/physics/
// test_engine_vs_model.cpp), 1.3 mm over the 0.3 m driven after it. Twice their sum.
constexpr double kCornerEnd_m = 0.009;

// The smooth route's scenario (worlds/route_smooth_turns.yaml: the default robot, a motor a
// wheel, 0.3 m/s on 0.111 m corners) on a shorter route of three legs.
Scenario smoothJog(bool allow_for_slide) {
  const std::string yaml = R"(name: jog
robot:
  urdf: ../urdf/amr_skid4.urdf
  motor: ../urdf/motors/pololu_37d_12v_50to1.yaml
  viscous_N_s_per_m: 0.2
floor: {lateral_friction: 1.0, rolling_friction_m: 0.0}
route:
  strategy: smooth
  corner_radius_m: 0.111
  allow_for_slide: )" + std::string(allow_for_slide ? "true" : "false") +
                           R"(
  waypoints_m: [[0, 0], [1.2, 0], [1.2, 1.2], [2.4, 1.2]]
limits: {v_max_m_s: 0.3, a_max_m_s2: 0.3, w_max_rad_s: 2.7, alpha_max_rad_s2: 4.0}
driver: {supply_V: 12}
controller: {Kp_V_per_rad_s: 2.0, Ki_V_per_rad: 20.0, feedforward: extended}
sim: {dt_s: 0.001, log_interval_s: 0.01}
)";
  return loadScenarioText({AMRTWIN_SOURCE_DIR "/worlds/jog.yaml", yaml});
}
const Pose2 kJogGoal{2.4, 1.2, 0.0};
}  // namespace

TEST_CASE("a tight smooth corner, open loop: the extended model ends where Bullet does") {
  RunConfig c = smoothJog(false).run;
  c.profile = test::smoothCorner(0.3, 0.3, 4.0, 2.5);  // 0.12 m radius at the peak
  c.pose_tracking = false;
  c.variant = Variant::Extended;
  const BackendResult phys = runPhysics(c), model = runAnalytic(c);
  INFO("physics ends at " << phys.final_pose.x_m << ", " << phys.final_pose.y_m << "; model at "
                          << model.final_pose.x_m << ", " << model.final_pose.y_m << " ("
                          << model.final_pose_error_m << " m from the command's end)");
  CHECK(apart_m(phys.final_pose, model.final_pose) < kCornerEnd_m);
}

namespace {
// [m] Bullet's end against the route's goal after two tight corners, the plan allowing for the
// model's slide: what the model leaves is the slide's 4 % (3 mm a corner) and the corners'
// 0.14-0.25 deg of heading over the 1.2 m driven after each (3-5 mm a corner). Twice their sum
// over two corners; without the allowance Bullet ends 3-4 times as far off.
constexpr double kPlannedJogEnd_m = 0.03;
}  // namespace

TEST_CASE(
    "two tight smooth corners planned for the slide: Bullet's open-loop robot ends on the "
    "route's goal") {
  const Scenario planned = smoothJog(true), plain = smoothJog(false);
  RunConfig c = planned.run;
  c.pose_tracking = false;
  const BackendResult phys = runPhysics(c);
  RunConfig c0 = plain.run;
  c0.pose_tracking = false;
  const BackendResult phys0 = runPhysics(c0);
  INFO("planned for the slide: " << apart_m(phys.final_pose, kJogGoal) << " m from the goal; not: "
                                 << apart_m(phys0.final_pose, kJogGoal) << " m");
  CHECK(apart_m(phys.final_pose, kJogGoal) < kPlannedJogEnd_m);
  CHECK(apart_m(phys0.final_pose, kJogGoal) > kPlannedJogEnd_m);
}

namespace {
// The CoM 6.6 cm behind the axle midline (the bullet3 Husky's) on amrtwin's Husky-size robot,
// through a 1 m square of in-place turns at 1 rad/s.
Scenario huskyPivotSquare(const std::string& reference) {
  const std::string yaml = R"(name: husky_pivot
robot:
  urdf: ../urdf/husky_like.urdf
  motor: ../urdf/motors/maxon_re40_24v_gp52c_81to1.yaml
  drive: per_side
  com_offset_x_m: -0.066
  viscous_N_s_per_m: 2.0
floor: {lateral_friction: 1.0, rolling_friction_m: 0.0}
route:
  strategy: sharp
  reference_point: )" + reference +
                           R"(
  waypoints_m: [[0, 0], [1, 0], [1, 1], [0, 1], [0, 0]]
limits: {v_max_m_s: 0.5, a_max_m_s2: 0.5, w_max_rad_s: 1.0, alpha_max_rad_s2: 2.0}
driver: {supply_V: 24, current_limit_A: 30}
controller: {Kp_V_per_rad_s: 2.0, Ki_V_per_rad: 20.0, feedforward: extended}
sim: {dt_s: 0.001, log_interval_s: 0.01}
)";
  return loadScenarioText({AMRTWIN_SOURCE_DIR "/worlds/husky_pivot.yaml", yaml});
}
// [m] Each backend's end against the route's goal, the plan turning about the model's pivot: the
// plan's pivot is the lumped one (icr_x, the in-place solution on the motors' linear law), the
// extended pose and Bullet follow the full solution at each step, 3 mm a turn apart (measured:
// 12.7 mm and 13.5 mm over the four turns; 0.0 and 1.1 mm with the plan on the full solution,
// route.allow_for_slide). Twice the four turns' 13 mm.
constexpr double kPivotSquareEnd_m = 0.026;
}  // namespace

TEST_CASE(
    "a robot with its CoM behind the axles through a square of in-place turns: planned "
    "about its pivot, model and physics end on the goal") {
  for (const char* reference : {"base_frame", "pivot"}) {
    const Scenario sc = huskyPivotSquare(reference);
    RunConfig c = sc.run;
    c.pose_tracking = false;
    c.variant = Variant::Extended;
    const BackendResult phys = runPhysics(c), model = runAnalytic(c);
    // The goal the route's reference point is planned to reach: the last waypoint for the base
    // frame, the base frame ahead of the pivot on it (facing −y) for the pivot.
    const double ahead = std::string(reference) == "pivot" ? sc.run.start.x_m : 0.0;
    const Pose2 goal{0.0, -ahead, 0.0};
    INFO(reference << ": physics " << apart_m(phys.final_pose, goal) << " m, model "
                   << apart_m(model.final_pose, goal) << " m from the goal");
    CHECK(apart_m(phys.final_pose, goal) < kPivotSquareEnd_m);
    CHECK(apart_m(model.final_pose, goal) < kPivotSquareEnd_m);
  }
}
