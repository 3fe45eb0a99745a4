// The calibration's fit core on a closed-form twin (the extended model's steady kinematics:
// differential drive with its effective track L_eff, replay/replay_score.h): synthetic logs from
// known parameters, recovered; parameters a log cannot determine reported so; a robot the model
// cannot represent reported as a misfit. Each case runs in well under a second (closed-form
// replays, 40-60 segments of 40 samples).
#include <catch2/catch.hpp>
#include <cmath>

#include "calibrate/fit_problem.h"
#include "calibrate/holdout.h"
#include "fit_test_helpers.h"
#include "replay/replay.h"
#include "replay/replay_score.h"
#include "synthetic_log.h"

using namespace amr;
using namespace amr::test;

namespace {

ReplayTrace steadyKinematics(const RunConfig& cfg, const LogSegment& seg) {
  const AnalyticCoeffs c = coefficients(lumpedAnalytic(cfg, Variant::Extended));
  return idealDiffDrive(seg, c.R_m, c.L_m);
}

const std::vector<const FitParameter*>& turningParams() {
  static const auto p = named({"physics.longitudinal_friction_ratio", "robot.wheel_radius_scale"});
  return p;
}

// n segments from the default robot with the friction ratio 0.55 and wheels 4 % larger, on the
// closed-form twin, with the default sensor noise.
std::vector<LogSegment> knownRobotLog(int n, bool straight, unsigned seed) {
  const RunConfig truth = trialConfig(defaultScenario(), turningParams(), {0.55, 1.04});
  return test::synthesise([&](const LogSegment& s) { return steadyKinematics(truth, s); }, n, 10.0,
                          straight, {}, seed);
}

}  // namespace

TEST_CASE(
    "calibrate: the fit recovers the friction ratio and wheel radius scale of a known "
    "robot from noisy wheel speeds and poses",
    "[calibrate]") {
  const Scenario& sc = defaultScenario();
  const auto segs = knownRobotLog(60, false, 7);
  FitSettings fs;
  fs.params = named({"physics.longitudinal_friction_ratio", "robot.wheel_radius_scale",
                     "floor.lateral_friction"});
  const FitReport r = fitSegments(sc, segs, fs, steadyKinematics);
  REQUIRE(r.converged);
  CHECK_FALSE(r.misfit);
  const auto& ratio = estimate(r, "physics.longitudinal_friction_ratio");
  const auto& scale = estimate(r, "robot.wheel_radius_scale");
  REQUIRE(ratio.identifiable);
  REQUIRE(scale.identifiable);
  CHECK(std::abs(ratio.value - 0.55) < kCoverage * ratio.std_error);
  CHECK(std::abs(scale.value - 1.04) < kCoverage * scale.std_error);
  CHECK(ratio.std_error < 0.02 * ratio.value);  // the data determine it to 2 %
  CHECK(r.cost_after < 0.1 * r.cost_before);
  // The friction magnitude does not move the kinematics: not identifiable, no value.
  const auto& mu = estimate(r, "floor.lateral_friction");
  CHECK_FALSE(mu.identifiable);
  CHECK(mu.value == 0);
  CHECK(mu.reason.find("do not change") != std::string::npos);
  REQUIRE(r.correlated.size() == 2);
  CHECK(std::abs(r.correlation(0, 1)) < 1.0);
}

TEST_CASE("calibrate: straight-line logs leave the turning parameter not identifiable",
          "[calibrate]") {
  const Scenario& sc = defaultScenario();
  const auto segs = knownRobotLog(40, true, 11);
  FitSettings fs;
  fs.params = turningParams();
  const FitReport r = fitSegments(sc, segs, fs, steadyKinematics);
  REQUIRE(r.converged);
  CHECK_FALSE(estimate(r, "physics.longitudinal_friction_ratio").identifiable);
  checkRecovered(r, "robot.wheel_radius_scale", 1.04);
}

TEST_CASE("calibrate: a robot the model cannot represent is a misfit, not a calibration",
          "[calibrate]") {
  // Its left wheels 30 % larger than its right: it pulls to one side, which one radius scale and
  // one track cannot give.
  const Scenario& sc = defaultScenario();
  const double R = sc.run.robot.wheel_radius_m, L = sc.run.robot.track_m;
  const auto segs = test::synthesise(
      [&](const LogSegment& s) {
        LogSegment lopsided = s;
        for (double& w : lopsided.wheel_left_rad_s) w *= 1.3;
        return idealDiffDrive(lopsided, R, L);
      },
      40, 10.0, false, {}, 13);
  FitSettings fs;
  fs.params = named({"physics.longitudinal_friction_ratio", "robot.wheel_radius_scale"});
  const FitReport r = fitSegments(sc, segs, fs, steadyKinematics);
  CHECK(r.misfit);
  CHECK(r.reduced_chi_square > kMisfitChiSquare);
}

TEST_CASE("calibrate: a solve stopped at its iteration limit says it did not converge",
          "[calibrate]") {
  const Scenario& sc = defaultScenario();
  const auto params = named({"physics.longitudinal_friction_ratio", "robot.wheel_radius_scale"});
  const RunConfig truth = trialConfig(sc, params, {0.4, 1.2});
  const auto segs = test::synthesise(
      [&](const LogSegment& s) { return steadyKinematics(truth, s); }, 20, 10.0, false, {}, 17);
  FitSettings fs;
  fs.params = params;
  fs.max_iterations = 1;
  const FitReport r = fitSegments(sc, segs, fs, steadyKinematics);
  CHECK_FALSE(r.converged);
  CHECK_FALSE(r.termination.empty());
}

TEST_CASE("calibrate: a trial applies its values and lumps the model again", "[calibrate]") {
  const Scenario& sc = defaultScenario();
  const RunConfig cfg = trialConfig(
      sc,
      named({"robot.wheel_radius_scale", "robot.payload_kg", "robot.com_offset_x_m",
             "physics.longitudinal_friction_ratio", "robot.motor_params.gear_efficiency"}),
      {1.1, 5.0, 0.02, 0.5, 0.6});
  CHECK(cfg.robot.wheel_radius_m == Approx(1.1 * sc.run.robot.wheel_radius_m).epsilon(1e-12));
  CHECK(cfg.robot.mass_kg == Approx(sc.run.robot.mass_kg + 5.0).epsilon(1e-12));
  CHECK(cfg.physics.contact_law == ContactLaw::Ellipse);
  CHECK(cfg.physics.longitudinal_friction_ratio == 0.5);
  CHECK(cfg.motor.efficiency == 0.6);
  CHECK(cfg.motor.Kt_Nm_per_A() == Approx(sc.run.motor.Kt_Nm_per_A()).epsilon(1e-12));
  // The CoM moves by the root link's share of the mass times the offset.
  const double root_share =
      (sc.run.robot.description.link(sc.run.robot.description.root_link)->mass_kg + 5.0) /
      (sc.run.robot.mass_kg + 5.0);
  CHECK(cfg.robot.com_B_m.x() -
            trialConfig(sc, named({"robot.payload_kg"}), {5.0}).robot.com_B_m.x() ==
        Approx(0.02 * root_share).epsilon(1e-9));
  // The scenario's own values change nothing.
  const RunConfig same = trialConfig(sc, named({"robot.wheel_radius_scale"}), {1.0});
  CHECK(same.robot.wheel_radius_m == sc.run.robot.wheel_radius_m);
  CHECK(same.robot.mass_kg == sc.run.robot.mass_kg);
}

TEST_CASE("calibrate: every trial replays at the fit's step, not the file's", "[calibrate]") {
  // A trial resolves the scenario's spec again: the fit's step must be there, not only in the
  // resolved run (once it was not, and every trial replayed at 1 ms).
  const Scenario& sc = defaultScenario();
  REQUIRE(fitStep(sc.run) != sc.run.dt_s);
  const RunConfig cfg = trialConfig(fitScenario(sc), named({"robot.wheel_radius_scale"}), {1.02});
  CHECK(cfg.dt_s == fitStep(sc.run));
}

TEST_CASE("calibrate: a held-out split is seeded, deterministic and by segment", "[calibrate]") {
  std::vector<LogSegment> segs(10);
  for (int i = 0; i < 10; ++i) segs[i].id = i;
  const SegmentSplit a = splitSegments(segs, 0.3, 5), b = splitSegments(segs, 0.3, 5),
                     c = splitSegments(segs, 0.3, 6);
  REQUIRE(a.held_out.size() == 3);
  CHECK(a.fit.size() == 7);
  for (size_t i = 0; i < 3; ++i) CHECK(a.held_out[i].id == b.held_out[i].id);
  bool differs = false;
  for (size_t i = 0; i < 3; ++i) differs |= a.held_out[i].id != c.held_out[i].id;
  CHECK(differs);
  CHECK(splitSegments(segs, 0.0, 5).held_out.empty());
  CHECK(splitSegments(segs, 0.99, 5).fit.size() == 1);
}

TEST_CASE(
    "calibrate: on the extended model's replay, a log with currents determines the friction "
    "magnitude too",
    "[calibrate]") {
  // The truth: the default robot on an ellipse floor (ratio 0.6), wheels 5 % larger, friction 0.7
  // of the scenario's. Its log: 6 segments of 1 s at 50 Hz, the wheel speeds through the encoders,
  // the pose with 1 cm / 0.01 rad noise and the side currents with 0.1 A (seeded). About 0.5 s.
  const Scenario& sc = defaultScenario();
  const auto params = named({"physics.longitudinal_friction_ratio", "robot.wheel_radius_scale",
                             "floor.lateral_friction"});
  const RunConfig truth = trialConfig(sc, params, {0.6, 1.05, 0.7});
  const BackendId model{BackendId::Engine::Analytic, Variant::Extended, false};
  const SegmentReplay replay = [&](const RunConfig& cfg, const LogSegment& s) {
    return replaySegment(cfg, s, model, ReplayInput::Wheels);
  };
  std::vector<ReplayTrace> truths;
  auto segs = test::synthesise(
      [&](const LogSegment& s) {
        truths.push_back(replay(truth, s));
        return truths.back();
      },
      6, 6.0, false, {}, 23, 1.0, 50.0);
  std::mt19937_64 rng(29);
  std::normal_distribution<double> current_noise(0.0, 0.1);  // [A] a driver's current sense
  for (size_t k = 0; k < segs.size(); ++k) {
    for (double i : truths[k].current_left_A)
      segs[k].current_left_A.push_back(i + current_noise(rng));
    for (double i : truths[k].current_right_A)
      segs[k].current_right_A.push_back(i + current_noise(rng));
  }
  FitSettings fs;
  fs.params = params;
  const FitReport r = fitSegments(sc, segs, fs, replay);
  REQUIRE(r.converged);
  CHECK_FALSE(r.misfit);
  const double truth_values[] = {0.6, 1.05, 0.7};
  for (size_t i = 0; i < params.size(); ++i) {
    const auto& e = estimate(r, params[i]->name());
    INFO(e.name << " = " << e.value << " +- " << e.std_error << ": " << e.reason);
    REQUIRE(e.identifiable);
    CHECK(std::abs(e.value - truth_values[i]) < kCoverage * e.std_error);
  }
}

TEST_CASE(
    "calibrate: the extended model's replay is smooth in the fitted parameters at the "
    "differencing step",
    "[calibrate]") {
  // The replay's Coulomb terms switch (stick-slip, the rolling sign): central differences at
  // kRelativeStep and at a tenth of it must agree, or the Jacobian is noise. The fit's own forward
  // differences at kRelativeStep must agree with them to kForwardAgreement: their error is the
  // curvature's h/2, and a Jacobian off by a fraction ε moves the standard errors by about ε and
  // the solution by ε of a standard error (its residuals are noise, uncorrelated with the error).
  // One segment of 1 s turning at 50 Hz; a few milliseconds.
  constexpr double kForwardAgreement = 0.01;
  const Scenario& sc = defaultScenario();
  const BackendId model{BackendId::Engine::Analytic, Variant::Extended, false};
  const auto segs = test::synthesise(
      [&](const LogSegment& s) { return replaySegment(sc.run, s, model, ReplayInput::Wheels); }, 1,
      6.0, false, {}, 31, 1.0, 50.0);
  for (const FitParameter* p : turningParams()) {
    const double x0 = scenarioValue(sc, *p);
    const auto yawEnd = [&](double x) {
      const ReplayTrace t =
          replaySegment(trialConfig(sc, {p}, {x}), segs[0], model, ReplayInput::Wheels);
      return t.yaw_rad.back();
    };
    const auto slope = [&](double h) {
      return (yawEnd(x0 + h * p->typical) - yawEnd(x0 - h * p->typical)) / (2 * h);
    };
    const double coarse = slope(kRelativeStep), fine = slope(0.1 * kRelativeStep);
    const double forward = (yawEnd(x0 + kRelativeStep * p->typical) - yawEnd(x0)) / kRelativeStep;
    INFO(p->name() << ": d(yaw_end)/d(x) " << coarse << " at the step, " << fine << " at a tenth, "
                   << forward << " forward");
    CHECK(std::abs(coarse) > 1e-3);                            // it does move the heading
    CHECK(std::abs(coarse - fine) < 1e-3 * std::abs(coarse));  // and smoothly: 0.1 % agreement
    CHECK(std::abs(forward - fine) < kForwardAgreement * std::abs(fine));
  }
}

TEST_CASE("calibrate: the fit's coarser replay step moves the replay by little of the noise",
          "[calibrate]") {
  // The Husky-size scenario the benchmark fits (1 ms), replayed at the fit's step: 4 windows of
  // 2 s at 100 Hz turning at up to ±5 rad/s. The poses and headings must agree to a twentieth of
  // the noise scales the residuals are divided by (measured: 1 mm and 3e-3 rad at most).
  const Scenario sc = loadScenario(std::string(AMRTWIN_SOURCE_DIR) + "/worlds/husky_square.yaml");
  RunConfig coarse = sc.run;
  coarse.dt_s = fitStep(sc.run);
  REQUIRE(coarse.dt_s == kFitStep_s);
  const BackendId model{BackendId::Engine::Analytic, Variant::Extended, false};
  const auto segs = test::synthesise(
      [&](const LogSegment& s) { return replaySegment(sc.run, s, model, ReplayInput::Wheels); }, 4,
      5.0, false, {}, 43, 2.0, 100.0);
  constexpr double kShare = 0.05;  // of the noise scale: 1 mm of 2 cm, 1e-3 rad of 0.02
  for (const LogSegment& s : segs) {
    const ReplayTrace fine = replaySegment(sc.run, s, model, ReplayInput::Wheels),
                      rough = replaySegment(coarse, s, model, ReplayInput::Wheels);
    for (size_t i = 0; i < s.size(); ++i) {
      CHECK(std::hypot(rough.x_m[i] - fine.x_m[i], rough.y_m[i] - fine.y_m[i]) < kShare * 0.02);
      CHECK(std::abs(rough.yaw_rad[i] - fine.yaw_rad[i]) < kShare * 0.02);
    }
  }
}
