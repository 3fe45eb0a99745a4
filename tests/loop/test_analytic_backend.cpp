#include <catch2/catch.hpp>
#include <cmath>

#include "loop/analytic_backend.h"
#include "report/summary_json.h"
#include "run/run_scenario.h"
#include "scenario/scenario.h"

using namespace amr;

namespace {
const std::string kSharp = AMRTWIN_SOURCE_DIR "/worlds/square_sharp_corners.yaml";
const std::string kRounded = AMRTWIN_SOURCE_DIR "/worlds/square_rounded_corners.yaml";

// The motor ledger is exact per step; the robot side takes the plant's mid-step speeds while the
// back-EMF uses the step-start speed, an O(dt) mismatch of ~1e-4 of the input at 1 ms.
constexpr double kAnalyticLedgerClosure = 1e-3;
// With the feed-forward of the plant's own inverse, the PI only corrects the one-step lag of the
// motor current: the applied torque integral stays within 0.5 % of the Simulink-block figure.
constexpr double kModelMatchedTorque = 5e-3;
// Tracking with a model-matched feed-forward: sub-millimetre at the end of a 4 m square. The
// extended model's chassis slides out of the rounded square's tight corners (its pose carries
// the lateral velocity of its Coulomb solution, 73 mm at the end, as physics' 74 mm:
// docs/routes.md), which no wheel-speed target undoes: there it is the sharp square's alone.
constexpr double kModelMatchedPose_m = 1e-3;
// ... and so the distance driven is the commanded path length to 0.4 mm in 4 m.
constexpr double kModelMatchedDistance = 1e-4;
// [A] The squares accelerate at 0.5 m/s² and turn at 6 rad/s² within the motors' limits: no motor
// current reaches the stall current V/Ra = 12 V / 2.18 Ω = 5.5 A.
constexpr double kBelowStall_A = 5.5;
// The skid moment ratio of the two variants is the geometric one; 1 % covers the extended
// model's side slip, which shifts a little sliding into the yaw ramps.
constexpr double kSkidMomentRatioMargin = 1.01;
// [m] Wheels held at 20.9 of 26.7 rad/s on 1 m legs fall behind the commanded pose by
// decimetres: 5 cm RMS is far above any tracking error of a profile the motors can follow.
constexpr double kSaturatedPathDeviation_m = 0.05;
// 5 kg on the 8 kg robot adds 62 % to every load-proportional loss (rolling, sliding, inertia);
// the load-independent no-load current keeps the charge's rise lower, but above 20 %.
constexpr double kFiveKgMoreCharge = 1.2;

RunOptions analyticOnly() {
  RunOptions o;
  o.physics = o.physics_tracked = false;
  return o;
}

double commandedDistance(const Scenario& sc) {
  double d = 0;
  for (const auto& p : sc.run.profile.pieces())
    d += std::abs(p.v0_m_s * p.duration_s + 0.5 * p.a_m_s2 * p.duration_s * p.duration_s);
  return d;
}
}  // namespace

TEST_CASE("both squares: ledger closes, tracking is tight, paper figure matches the block") {
  for (const std::string& file : {kSharp, kRounded}) {
    const Scenario sc = loadScenario(file);
    const ScenarioRun run = runScenario(sc, analyticOnly());
    REQUIRE(run.results.size() == 2);
    INFO(file);
    for (const BackendResult& r : run.results) {
      INFO(r.backend);
      CHECK(std::abs(r.ledger.residualFraction()) < kAnalyticLedgerClosure);
      if (file == kSharp || r.backend == "analytic:paper")
        CHECK(r.final_pose_error_m < kModelMatchedPose_m);
      CHECK(r.saturation.empty());
      CHECK(r.distance_m == Approx(commandedDistance(sc)).epsilon(kModelMatchedDistance));
      CHECK(r.energy_Wh == Approx(r.charge_Ah * sc.run.driver.supply_V));
      CHECK(r.peak_motor_current_A < kBelowStall_A);
    }
    const double block = run.paper_block.paper_integrated_torque_Nms;
    CHECK(run.results[0].backend == "analytic:paper");
    CHECK(run.results[0].paper_integrated_torque_Nms == Approx(block).epsilon(kModelMatchedTorque));
  }
}

TEST_CASE("the extended variant costs less than the paper's on this robot, for known reasons") {
  // a = 0.10 m < b = 0.14 m: on Coulomb's circle the skid moment μ·m·g·a·√(a²+b²)/b is 0.88× the
  // paper's μ·m·g·L/2, and the paper's rolling resistance keeps pushing at rest while rotating in
  // place.
  const Scenario sc = loadScenario(kSharp);
  const ScenarioRun run = runScenario(sc, analyticOnly());
  CHECK(run.results[1].ledger.sliding_friction_J <
        run.results[0].ledger.sliding_friction_J * (0.10 * std::hypot(0.10, 0.14) / (0.14 * 0.14)) *
            kSkidMomentRatioMargin);
  CHECK(run.results[1].charge_Ah < run.results[0].charge_Ah);
}

TEST_CASE("two identical runs give identical bytes") {
  const Scenario sc = loadScenario(kRounded);
  const std::string a = summaryJson(runScenario(sc, analyticOnly())).dump();
  const std::string b = summaryJson(runScenario(sc, analyticOnly())).dump();
  CHECK(a == b);
}

TEST_CASE("a profile faster than the motors can follow is flagged, not silently distorted") {
  Scenario sc = loadScenario(kSharp);
  sc.limits.v_max_m_s = 1.6;   // wheel speed 26.7 rad/s > the 20.9 rad/s no-load speed
  sc.limits.a_max_m_s2 = 3.0;  // so that 1 m legs reach it
  sc.run.profile = buildProfile(sc.route, sc.limits);
  const BackendResult r = runAnalytic(sc.run);
  REQUIRE_FALSE(r.saturation.empty());
  CHECK(r.saturation.front().kind == "voltage");
  CHECK(r.path_deviation_rms_m > kSaturatedPathDeviation_m);
}

TEST_CASE("a heavier robot draws more charge over the same route") {
  Scenario sc = loadScenario(kRounded);
  const double base = runAnalytic(sc.run).charge_Ah;
  addPayload(sc.run, 5.0);  // the robot heavier, its lumped parameters with it
  CHECK(runAnalytic(sc.run).charge_Ah > base * kFiveKgMoreCharge);
}
