// Synthetic truth from physics (issue 21 item 5): drive logs made by the Bullet backend replaying
// a robot with known changed parameters, through a sensor's noise (encoder quantisation, pose
// noise, current noise; seeded), fitted on the extended analytic model as `amrtwin calibrate`
// does. The fit must recover the truth within its standard errors plus the model–physics
// disagreement issue 22 measured; a straight-line log leaves the turning parameters not
// identifiable; a robot the model cannot represent is a misfit. About 2 s together (8 segments of
// 1 s at 50 Hz on physics, then the fit's few thousand analytic replays).
#include <catch2/catch.hpp>
#include <cmath>
#include <random>

#include "calibrate/fit_problem.h"
#include "fit_test_helpers.h"
#include "replay/replay.h"
#include "synthetic_log.h"

using namespace amr;
using namespace amr::test;

namespace {

const BackendId kModel{BackendId::Engine::Analytic, Variant::Extended, false};
const BackendId kPhysics{BackendId::Engine::Physics, Variant::Extended, false};

ReplayTrace onModel(const RunConfig& cfg, const LogSegment& s) {
  return replaySegment(cfg, s, kModel, ReplayInput::Wheels);
}

// The extended model against physics in effective track, skid moment and yaw rate, for CoM
// offsets to ±0.4·a and both drives (issue 22, tests/physics/test_engine_vs_model.cpp's
// kAxleLoads). A parameter the fit reads from the yaw rate is off by up to this in the yaw rate,
// turned into its own unit by the model's sensitivity (yawBias); the friction magnitude, read
// from the skid moment's torque (∝ μ), by up to this fraction of itself.
constexpr double kModelPhysicsAgreement = 0.03;
// [A] σ of a motor driver's current sense (log_residuals.cpp states 0.1-0.3 A).
constexpr double kCurrentNoise_A = 0.1;

// 8 segments of 1 s at 50 Hz, wheel speeds within ±6 rad/s (the default 12 V motor follows them
// unsaturated), on physics with `truth`; encoder counts, pose and current noise.
std::vector<LogSegment> physicsLog(const RunConfig& truth, bool straight, unsigned seed) {
  std::vector<ReplayTrace> traces;
  auto segs = test::synthesise(
      [&](const LogSegment& s) {
        traces.push_back(replaySegment(truth, s, kPhysics, ReplayInput::Wheels));
        return traces.back();
      },
      8, 6.0, straight, {}, seed, 1.0, 50.0);
  std::mt19937_64 rng(seed + 1);
  std::normal_distribution<double> noise(0.0, kCurrentNoise_A);
  for (size_t k = 0; k < segs.size(); ++k) {
    for (double i : traces[k].current_left_A) segs[k].current_left_A.push_back(i + noise(rng));
    for (double i : traces[k].current_right_A) segs[k].current_right_A.push_back(i + noise(rng));
  }
  return segs;
}

// The error in params[i] that a yaw-rate disagreement of kModelPhysicsAgreement makes: that
// fraction of the yaw rate over its sensitivity ∂ω/∂θ_i on the model at `values`, turning in
// place at ±3 rad/s.
double yawBias(const std::vector<const FitParameter*>& params, const std::vector<double>& values,
               size_t i) {
  LogSegment s;
  s.source = "in place";
  for (int k = 0; k < 25; ++k) {
    s.t_s.push_back(0.02 * k);
    s.wheel_left_rad_s.push_back(-3.0);
    s.wheel_right_rad_s.push_back(3.0);
  }
  const auto yawRate = [&](double dx) {
    std::vector<double> v = values;
    v[i] += dx;
    return onModel(trialConfig(defaultScenario(), params, v), s).yaw_rate_rad_s.back();
  };
  const double h = 0.01 * params[i]->typical;
  const double slope = (yawRate(h) - yawRate(-h)) / (2 * h);
  return kModelPhysicsAgreement * std::abs(yawRate(0)) / std::abs(slope);
}

}  // namespace

TEST_CASE(
    "calibrate: a physics log of a robot with changed friction, ellipse, wheel radius and CoM "
    "is fitted back to them on the model",
    "[calibrate][physics]") {
  // The truth: the default robot on an ellipse floor (μ_long/μ_lat 0.6), wheels 5 % larger,
  // the floor's friction 0.7, the CoM 3 cm behind the wheel centres (0.24·a).
  const Scenario& sc = defaultScenario();
  const auto params = named({"physics.longitudinal_friction_ratio", "robot.wheel_radius_scale",
                             "floor.lateral_friction", "robot.com_offset_x_m"});
  const std::vector<double> truth = {0.6, 1.05, 0.7, -0.03};
  const auto segs = physicsLog(trialConfig(sc, params, truth), false, 23);
  FitSettings fs;
  fs.params = params;
  const FitReport r = fitSegments(sc, segs, fs, onModel);
  REQUIRE(r.converged);
  CHECK_FALSE(r.misfit);
  CHECK(r.cost_after < 0.05 * r.cost_before);
  const double bias[] = {yawBias(params, truth, 0), 0.0, kModelPhysicsAgreement * truth[2],
                         yawBias(params, truth, 3)};
  for (size_t i = 0; i < params.size(); ++i) {
    const auto& e = estimate(r, params[i]->name());
    INFO(e.name << " = " << e.value << " +- " << e.std_error << " for " << truth[i]
                << ", model-physics allowance " << bias[i] << ": " << e.reason);
    REQUIRE(e.identifiable);
    CHECK(std::abs(e.value - truth[i]) < kCoverage * e.std_error + bias[i]);
    // and the allowance is not the whole answer: the fit moved well away from the scenario's
    CHECK(std::abs(e.value - truth[i]) < 0.5 * std::abs(truth[i] - e.initial));
  }
}

TEST_CASE("calibrate: a straight-line physics log leaves the turning parameters not identifiable",
          "[calibrate][physics]") {
  const Scenario& sc = defaultScenario();
  const auto params = named(
      {"physics.longitudinal_friction_ratio", "robot.wheel_radius_scale", "robot.com_offset_x_m"});
  const std::vector<double> truth = {0.6, 1.05, -0.03};
  const FitReport r = fitSegments(sc, physicsLog(trialConfig(sc, params, truth), true, 37),
                                  FitSettings{params}, onModel);
  REQUIRE(r.converged);
  for (const char* turning : {"physics.longitudinal_friction_ratio", "robot.com_offset_x_m"}) {
    const auto& e = estimate(r, turning);
    INFO(turning << ": " << e.reason);
    CHECK_FALSE(e.identifiable);
    CHECK(e.value == 0);
  }
  checkRecovered(r, "robot.wheel_radius_scale", 1.05);
}

TEST_CASE("calibrate: a physics robot with mismatched tyres is a misfit, not a calibration",
          "[calibrate][physics]") {
  // Its left wheels 15 % larger than its right (the collision spheres physics rolls on): driving
  // straight it curves and its left motor works against the right, which one radius scale, one
  // friction and one CoM cannot give.
  const Scenario& sc = defaultScenario();
  RunConfig lopsided = sc.run;
  for (LinkDesc& l : lopsided.robot.description.links)
    if (l.name == lopsided.robot.wheels[kFrontLeft].link ||
        l.name == lopsided.robot.wheels[kRearLeft].link)
      for (Shape& c : l.collisions) c.radius_m *= 1.15;
  const auto params = named({"physics.longitudinal_friction_ratio", "robot.wheel_radius_scale",
                             "floor.lateral_friction", "robot.com_offset_x_m"});
  const FitReport r = fitSegments(sc, physicsLog(lopsided, true, 41), FitSettings{params}, onModel);
  INFO("chi2_red " << r.reduced_chi_square << ", " << r.termination);
  CHECK(r.converged);
  CHECK(r.misfit);
  CHECK(r.reduced_chi_square > kMisfitChiSquare);
}
