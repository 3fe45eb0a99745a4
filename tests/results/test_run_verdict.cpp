// Run verdicts (results/run_verdict.h): the goal tolerance, saturation, time-out and battery-empty
// warnings and notes, and the achieved time and distance beside the commanded ones.
#include <catch2/catch.hpp>
#include <cmath>

#include "loop/analytic_backend.h"
#include "report/summary_json.h"
#include "results/run_verdict.h"
#include "scenario/scenario.h"
#include "sizing/motor_sizing.h"

using namespace amr;

namespace {
const std::string kSharp = AMRTWIN_SOURCE_DIR "/worlds/square_sharp_corners.yaml";
const std::string kShift = AMRTWIN_SOURCE_DIR "/worlds/shift_route_sharp.yaml";
// The commanded path length is the profile's pieces summed in closed form: rounding only.
constexpr double kClosedForm = 1e-12;
// The distance driven by the extended model against the commanded 4 m: the speed loop's lag at
// each of the eight ramps and the corners' side slip, millimetres in all.
constexpr double kDrivenDistance = 1e-3;

bool has(const std::vector<RunWarning>& list, const std::string& kind) {
  for (const auto& w : list)
    if (w.kind == kind) return true;
  return false;
}
bool has(const BackendResult& r, const std::string& kind) { return has(r.warnings, kind); }

// A result whose pack reached its cutoff during the drive of its fourth mission, the robot still
// moving and (open-loop drift) off the pose commanded then: what a shift ends with.
BackendResult emptiedMidMission() {
  BackendResult r;
  r.duration_s = 400;
  r.distance_m = 100;           // three missions driven and part of the fourth
  r.final_speed_m_s = 0.8;      // would leave 0.14 m within 1 s: a time-out if judged
  r.final_pose_error_m = 0.18;  // beyond 0.14 m: goal missed if judged
  r.battery.emptied = true;
  r.battery.time_to_empty_s = 400;
  r.battery.soc_end = 0.021;
  r.battery.missions_completed = 3;
  r.battery.missions.resize(3);  // three missions and their dwells ended
  return r;
}
}  // namespace

TEST_CASE("verdict: tolerance scaled to the robot, each warning on its own cause", "[verdict]") {
  const RunConfig cfg = loadScenario(kSharp).run;
  const GoalTolerance tol = goalTolerance(cfg.robot);
  CHECK(tol.position_m == Approx(0.14));  // half the default robot's 0.28 m track
  BackendResult r;
  r.duration_s = cfg.profile.duration();
  r.distance_m = 4.0;  // the route driven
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

TEST_CASE("verdict: a robot that never moved missed its goal, though the square ends at its start",
          "[verdict]") {
  const RunConfig cfg = loadScenario(kSharp).run;
  BackendResult r;  // at the goal pose, at rest: where it started
  r.duration_s = cfg.profile.duration();
  r.arrived = true;
  r.distance_m = 0.001;  // wheels spinning on a floor without friction
  judgeRun(cfg, r);
  CHECK(has(r, "goal_missed"));
  CHECK_FALSE(r.arrived);  // so the achieved time is none, and the summary says why
  const nlohmann::json achieved = verdictJson(r).at("achieved");
  CHECK(achieved.at("time_s").is_null());
  CHECK(achieved.at("time_s_missing").get<std::string>().find("drove 0.001 m of the 4.000 m") !=
        std::string::npos);
  r.distance_m = 3.9;  // the route driven, a little cut at the corners
  r.arrived = true;
  judgeRun(cfg, r);
  CHECK(r.warnings.empty());
}

TEST_CASE("verdict: saturation after sizing passed names what the plan asked that sizing did not",
          "[verdict]") {
  const RunConfig cfg = loadScenario(AMRTWIN_SOURCE_DIR "/worlds/route_smooth_turns.yaml").run;
  REQUIRE_FALSE(sizeMotors(cfg).undersized());
  double t_arc = -1;  // a moment on a corner's arc: driving and turning at once
  for (const ProfilePiece& p : cfg.profile.pieces())
    if (t_arc < 0 && p.v0_m_s > 0 && p.w0_rad_s != 0) t_arc = p.t0_s + 0.5 * p.duration_s;
  REQUIRE(t_arc > 0);
  BackendResult r;
  r.duration_s = cfg.profile.duration();
  r.distance_m = 1e3;
  r.saturation.push_back({0, "voltage", t_arc, t_arc + 0.01});
  judgeRun(cfg, r);
  REQUIRE(has(r, "motor_saturation"));
  CHECK(r.warnings[0].message.find("motor sizing passed") != std::string::npos);
  CHECK(r.warnings[0].message.find("a turn and a drive at once") != std::string::npos);
}

TEST_CASE("verdict: the sharp square arrives, time and distance beside the commanded",
          "[verdict]") {
  RunConfig cfg = loadScenario(kSharp).run;
  cfg.variant = Variant::Extended;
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

TEST_CASE("verdict: a shift asked to run until empty ends at its cutoff as asked: a note",
          "[verdict]") {
  RunConfig cfg = loadScenario(kShift).run;
  REQUIRE(cfg.mission.enabled);
  REQUIRE(cfg.mission.repeat == 0);  // until_empty
  BackendResult r = emptiedMidMission();
  judgeRun(cfg, r);
  // Stopped mid-mission by the cutoff it was asked to reach: neither goal missed nor time-out.
  CHECK(r.warnings.empty());
  REQUIRE(r.notes.size() == 1);
  CHECK(r.notes[0].kind == "battery_empty");
  const std::string& msg = r.notes[0].message;
  CHECK(msg.find("reached its cutoff voltage at t = 400.0 s (0.11 h), SoC 0.021, after 3 "
                 "mission(s)") != std::string::npos);
  CHECK(msg.find("stopped mid-mission, 0.180 m from the pose commanded then") != std::string::npos);
  // A collapse is not the emptying asked for: the pack could not give what the drive asked.
  r.battery.collapsed = true;
  judgeRun(cfg, r);
  CHECK(r.notes.empty());
  CHECK(has(r, "battery_empty"));
  CHECK(r.warnings.size() == 1);
  // Until a state of charge: the cutoff came before it, mid-mission.
  r.battery.collapsed = false;
  cfg.mission.until_soc = 0.2;
  judgeRun(cfg, r);
  CHECK(r.notes.empty());
  CHECK(has(r, "battery_empty"));
  // Motor saturation is judged whatever stopped the run.
  cfg.mission.until_soc = 0;
  r.saturation.push_back({0, "voltage", 399.0, 399.5});
  judgeRun(cfg, r);
  CHECK(has(r.notes, "battery_empty"));
  CHECK(has(r, "motor_saturation"));
  CHECK(r.warnings.size() == 1);
}

TEST_CASE("verdict: repeat N whose pack emptied before the N-th mission is a failure",
          "[verdict]") {
  RunConfig cfg = loadScenario(kShift).run;
  cfg.mission.repeat = 5;
  BackendResult r = emptiedMidMission();
  judgeRun(cfg, r);
  CHECK(r.notes.empty());
  REQUIRE(r.warnings.size() == 1);  // battery_empty alone: not goal_missed, not time_out
  CHECK(r.warnings[0].kind == "battery_empty");
  CHECK(r.warnings[0].message.find("after 3 mission(s) of the 5 asked") != std::string::npos);
  // The five drives delivered, the pack empty in the last dwell, the robot at rest at its goal:
  // the run did what was asked, and its end is judged as any run's.
  r.battery.missions_completed = 5;
  r.battery.missions.resize(4);
  r.final_speed_m_s = 0;
  r.final_pose_error_m = 0.01;
  judgeRun(cfg, r);
  CHECK(r.warnings.empty());
  REQUIRE(r.notes.size() == 1);
  CHECK(r.notes[0].message.find("at rest in the dwell after a mission") != std::string::npos);
  r.final_pose_error_m = 0.5;
  judgeRun(cfg, r);
  CHECK(has(r, "goal_missed"));
}

TEST_CASE("verdict: a tiny pack on the shift, until empty against repeat 5", "[verdict]") {
  // 0.1 Ah of the 5 Ah pack: the extended model draws about 0.04 Ah a mission (0.48 Wh at ~13 V),
  // so the pack empties in the third mission, some 300 s into the run.
  RunConfig cfg = loadScenario(kShift).run;
  cfg.variant = Variant::Extended;
  cfg.log_time_series = false;
  cfg.battery.model.capacity_Ah = 0.1;
  const BackendResult until = runAnalytic(cfg);
  REQUIRE(until.battery.emptied);
  CHECK(until.battery.missions_completed >= 1);
  CHECK(until.battery.missions_completed < 5);
  CHECK(until.final_speed_m_s != 0);  // stopped while driving
  CHECK(until.warnings.empty());
  CHECK(has(until.notes, "battery_empty"));
  cfg.mission.repeat = 5;
  const BackendResult five = runAnalytic(cfg);
  CHECK(five.battery.missions_completed == until.battery.missions_completed);
  REQUIRE(five.warnings.size() == 1);
  CHECK(five.warnings[0].kind == "battery_empty");
  CHECK(five.notes.empty());
}

TEST_CASE("verdict: a momentary limit is a note with its duration, a sustained one a warning",
          "[verdict]") {
  const RunConfig cfg = loadScenario(kSharp).run;  // dt 1 ms
  BackendResult r;
  r.duration_s = cfg.profile.duration();
  r.distance_m = commandedDistance_m(cfg.profile);
  r.arrived = true;
  // One control period at the voltage limit: the loop's next step answers it.
  r.saturation.push_back({0, "voltage", 1.0, 1.001});
  judgeRun(cfg, r);
  CHECK_FALSE(has(r, "motor_saturation"));
  REQUIRE(r.notes.size() == 1);
  CHECK(r.notes[0].kind == "motor_saturation");
  CHECK(r.notes[0].message.find("0.001 s in all") != std::string::npos);
  // Two steps that cost the route 0.02 mm (a tenth of the 0.14 m tolerance is 14 mm): a note.
  SaturationInterval two{1, "voltage", 2.0, 2.002};
  two.error_growth_m = 2e-5;
  two.heading_growth_rad = 1e-4;
  r.saturation.push_back(two);
  judgeRun(cfg, r);
  CHECK_FALSE(has(r, "motor_saturation"));
  CHECK(r.notes.size() == 1);
  // Half a second that cost it 1° of heading (a tenth of 5° is 0.5°): the route sees it.
  SaturationInterval held{2, "voltage", 3.0, 3.5};
  held.error_growth_m = 0;  // a turn in place that fell 1° behind: heading only
  held.heading_growth_rad = degToRad(1.0);
  r.saturation.push_back(held);
  judgeRun(cfg, r);
  CHECK(has(r, "motor_saturation"));
  CHECK(r.notes.empty());
}
