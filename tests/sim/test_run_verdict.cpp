// Run verdicts (sim/run_verdict.h): the goal tolerance, saturation and time-out warnings, and the
// achieved time and distance beside the commanded ones.
#include <catch2/catch.hpp>
#include <cmath>

#include "scenario/scenario.h"
#include "sim/analytic_backend.h"
#include "sim/run_verdict.h"

using namespace amr;

namespace {
const std::string kSharp = AMRTWIN_SOURCE_DIR "/worlds/square_sharp_corners.yaml";
// The commanded path length is the profile's pieces summed in closed form: rounding only.
constexpr double kClosedForm = 1e-12;
// The distance driven by the extended model against the commanded 4 m: the speed loop's lag at
// each of the eight ramps and the corners' side slip, millimetres in all.
constexpr double kDrivenDistance = 1e-3;

bool has(const BackendResult& r, const std::string& kind) {
  for (const auto& w : r.warnings)
    if (w.kind == kind) return true;
  return false;
}
}  // namespace

TEST_CASE("verdict: tolerance scaled to the robot, each warning on its own cause", "[verdict]") {
  const RunConfig cfg = loadScenario(kSharp).run;
  const GoalTolerance tol = goalTolerance(cfg.robot);
  CHECK(tol.position_m == Approx(0.14));  // half the default robot's 0.28 m track
  BackendResult r;
  r.duration_s = cfg.profile.duration();
  judgeRun(cfg, r);
  CHECK(r.warnings.empty());
  r.final_pose_error_m = 0.13;
  r.final_heading_error_rad = -0.08;  // 4.6°
  judgeRun(cfg, r);
  CHECK(r.warnings.empty());
  r.final_pose_error_m = 0.15;
  judgeRun(cfg, r);
  CHECK(has(r, "goal_missed"));
  CHECK(r.warnings.size() == 1);
  r.final_pose_error_m = 0;
  r.final_heading_error_rad = 0.1;  // 5.7°
  judgeRun(cfg, r);
  CHECK(has(r, "goal_missed"));
  r.final_heading_error_rad = 0;
  r.final_speed_m_s = 0.15;  // would leave 0.14 m within 1 s
  judgeRun(cfg, r);
  CHECK(has(r, "time_out"));
  CHECK(r.warnings.size() == 1);
  r.final_speed_m_s = 0;
  r.saturation.push_back({2, "voltage", 1.0, 1.5});
  r.saturation.push_back({3, "voltage", 1.2, 1.6});
  judgeRun(cfg, r);
  REQUIRE(has(r, "motor_saturation"));
  CHECK(r.warnings[0].message.find("0.60 s") != std::string::npos);  // the union of [1, 1.6]
  CHECK(r.warnings[0].message.find("front_right, rear_right") != std::string::npos);
}

TEST_CASE("verdict: the sharp square arrives, time and distance beside the commanded",
          "[verdict]") {
  RunConfig cfg = loadScenario(kSharp).run;
  cfg.analytic.variant = Variant::Extended;
  const BackendResult r = runAnalytic(cfg);
  CHECK(r.warnings.empty());
  CHECK(r.commanded_duration_s == cfg.profile.duration());
  CHECK(r.commanded_distance_m == Approx(4.0).epsilon(kClosedForm));  // four 1 m legs
  CHECK(r.distance_m == Approx(4.0).epsilon(kDrivenDistance));
  REQUIRE(r.arrived);
  // The last leg ends at the goal on its heading: the robot enters 0.14 m of it 0.05 m before
  // braking at 0.3 m/s (0.1667 s), then brakes from 0.3 m/s at 0.5 m/s² (0.6 s, 0.09 m).
  const double hand = cfg.profile.duration() - (0.05 / 0.3 + 0.6);
  // The controller lags the command by a few steps at the end of the leg.
  constexpr double kArrivalLag_s = 0.01;
  CHECK(std::abs(r.arrival_time_s - hand) < kArrivalLag_s);
}
