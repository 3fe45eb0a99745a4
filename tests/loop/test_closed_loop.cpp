// runClosedLoop (sim/closed_loop.h) over a Plant that plays a script: the wheel speeds it reports
// are fixed in advance, so what the loop sends it (the motors' torques at the axles) and what the
// loop accumulates can be worked out by hand on the hand twin (hand_twin.h).
#include <catch2/catch.hpp>
#include <vector>

#include "../config/hand_twin.h"
#include "loop/closed_loop.h"

using namespace amr;

namespace {
// A handful of products of round numbers: rounding only.
constexpr double kRounding = 1e-12;

class ScriptedPlant final : public Plant {
 public:
  // speeds[n]: the four wheel speeds reported before step n (the last repeats); v: the forward
  // speed it reports, its pose advancing by v·dt a step.
  ScriptedPlant(std::vector<std::array<double, kWheels>> speeds, double v, double dt)
      : speeds_(std::move(speeds)), v_(v), dt_(dt) {}
  double wheelSpeed(int k) const override {
    return speeds_[std::min(steps(), speeds_.size() - 1)][k];
  }
  void step(const std::array<double, kWheels>& torque_Nm) override {
    received.push_back(torque_Nm);
    x_m_ += v_ * dt_;
  }
  Pose2 pose() const override { return {x_m_, 0, 0}; }
  Twist twist() const override { return {v_, 0, 0}; }
  BodyState body() const override { return {}; }
  void beginAccounting() override { accounting_from = steps(); }
  void report(BackendResult& r) const override {
    r.ledger.kinetic_energy_change_J = kReportedKinetic_J;
    reported_after = steps();
  }
  size_t steps() const { return received.size(); }

  static constexpr double kReportedKinetic_J = 0.125;
  std::vector<std::array<double, kWheels>> received;
  size_t accounting_from = 99;
  mutable size_t reported_after = 99;

 private:
  std::vector<std::array<double, kWheels>> speeds_;
  double v_, dt_, x_m_ = 0;
};

LoopSetup setupFor(const RunConfig& cfg) {
  LoopSetup s;
  s.feedforward = lumpedAnalytic(cfg, Variant::Extended);  // R 0.1 m: ω* = v/R = 5 rad/s
  return s;
}

// Five steps with every wheel at 4 rad/s, then five at 6 rad/s.
std::vector<std::array<double, kWheels>> slowThenFast() {
  std::vector<std::array<double, kWheels>> s(5, {4, 4, 4, 4});
  s.resize(10, {6, 6, 6, 6});
  return s;
}
}  // namespace

TEST_CASE("closed loop: the torques a scripted plant receives and the ledger they make") {
  const RunConfig cfg = test::handTwin();
  ScriptedPlant plant(slowThenFast(), 0.4, cfg.dt_s);
  std::vector<StepSample> seen;
  const BackendResult r =
      runClosedLoop(cfg, plant, setupFor(cfg), [&](const StepSample& x) { seen.push_back(x); });
  // One plant step per step of the 0.1 s profile, no settling (no contact); the accounting from
  // the first, the plant's report after the last.
  REQUIRE(plant.steps() == 10);
  CHECK(plant.accounting_from == 0);
  CHECK(plant.reported_after == 10);
  // At 4 rad/s: V = 0.5·5 + 2·(5 − 4) = 4.5 V, i = (4.5 − 0.5·4)/1 = 2.5 A, τ = 0.5·2.5 =
  // 1.25 N·m. At 6 rad/s: V = 2.5 − 2 = 0.5 V, i = (0.5 − 3)/1 = −2.5 A, τ = −1.25 N·m.
  for (size_t n = 0; n < 10; ++n)
    for (int k = 0; k < kWheels; ++k) {
      INFO("step " << n << ", wheel " << k);
      CHECK(plant.received[n][k] == Approx(n < 5 ? 1.25 : -1.25).epsilon(kRounding));
    }
  // A motor a wheel: V·i = 11.25 W for 5 steps, −1.25 W for 5, 10 ms each: 0.5 J a motor.
  const EnergyLedger& L = r.ledger;
  CHECK(L.electrical_input_J == Approx(4 * 0.5).epsilon(kRounding));
  // Ra·i² = 6.25 W for all 10 steps: 0.625 J a motor.
  CHECK(L.copper_loss_J == Approx(4 * 0.625).epsilon(kRounding));
  // τ·ω = 5 W, then −7.5 W: −0.125 J a motor; a lossless gearbox loses nothing. The motors close:
  // 0.5 = 0.625 − 0.125.
  CHECK(L.wheel_work_J == Approx(4 * -0.125).epsilon(kRounding));
  CHECK(L.gear_friction_loss_J == Approx(0).margin(kRounding));
  // The bus: 45 W drawn for 50 ms, 5 W returned for 50 ms.
  CHECK(L.battery_drawn_J == Approx(2.25).epsilon(kRounding));
  CHECK(L.regenerated_J == Approx(0.25).epsilon(kRounding));
  // The plant's half, as it reported it.
  CHECK(L.kinetic_energy_change_J == ScriptedPlant::kReportedKinetic_J);
  // The plant's pose and speed: 0.4 m/s for 0.1 s.
  CHECK(r.distance_m == Approx(0.04).epsilon(kRounding));
  CHECK(r.final_pose.x_m == Approx(0.04).epsilon(kRounding));
  CHECK(r.duration_s == Approx(0.1).epsilon(kRounding));
  CHECK(r.peak_motor_current_A == Approx(2.5).epsilon(kRounding));
  // The observer saw each step's end; the log kept every 5th step.
  REQUIRE(seen.size() == 10);
  CHECK(seen[9].t_s == Approx(0.1).epsilon(kRounding));
  CHECK(seen[0].electrical_W[kFrontLeft] == Approx(11.25).epsilon(kRounding));
  CHECK(seen[5].wheel_speed_rad_s[kRearRight] == 6);
  REQUIRE(r.log.size() == 2);
  CHECK(r.log[0].voltage_V[kFrontRight] == Approx(4.5).epsilon(kRounding));
  CHECK(r.log[1].current_A[kRearLeft] == Approx(-2.5).epsilon(kRounding));
}

TEST_CASE("closed loop: a motor a side measures its side's mean speed and splits its torque") {
  RunConfig cfg = test::handTwin();
  cfg.drive = DriveTopology::PerSide;
  // Front wheels at 3 rad/s, rear at 5: each side's controller sees 4 rad/s, as above, and its one
  // motor's 1.25 N·m is shared by the side's two wheels.
  ScriptedPlant plant({{3, 5, 3, 5}}, 0.4, cfg.dt_s);
  std::vector<StepSample> seen;
  const BackendResult r =
      runClosedLoop(cfg, plant, setupFor(cfg), [&](const StepSample& x) { seen.push_back(x); });
  REQUIRE(plant.steps() == 10);
  for (int k = 0; k < kWheels; ++k) CHECK(plant.received[3][k] == Approx(0.625).epsilon(kRounding));
  // The motor turns at the side's mean speed: V = 4.5 V, i = 2.5 A as above; two motors, 11.25 W
  // each for 0.1 s. Its power split half to each wheel in the observer.
  CHECK(r.ledger.electrical_input_J == Approx(2 * 1.125).epsilon(kRounding));
  CHECK(r.ledger.wheel_work_J == Approx(2 * 0.5).epsilon(kRounding));
  CHECK(seen[0].electrical_W[kRearLeft] == Approx(5.625).epsilon(kRounding));
  CHECK(seen[0].motor_torque_Nm[kFrontRight] == Approx(0.625).epsilon(kRounding));
}

TEST_CASE("closed loop: a contact plant settles under motors holding still before the run") {
  const RunConfig cfg = test::handTwin();
  LoopSetup setup = setupFor(cfg);
  setup.contact = true;
  setup.settle_s = 0.03;  // 3 steps of 10 ms
  ScriptedPlant plant({{1, 1, 1, 1}}, 0.4, cfg.dt_s);
  const BackendResult r = runClosedLoop(cfg, plant, setup);
  REQUIRE(plant.steps() == 13);
  CHECK(plant.accounting_from == 3);
  // Settling holds ω* = 0: V = 2·(0 − 1) = −2 V, i = (−2 − 0.5)/1 = −2.5 A, τ = −1.25 N·m.
  CHECK(plant.received[0][kFrontLeft] == Approx(-1.25).epsilon(kRounding));
  // In the run: V = 2.5 + 2·4 = 10.5 V, i = 10 A, τ = 5 N·m; only the run's 10 steps are
  // accounted: 4 · 105 W · 0.1 s.
  CHECK(plant.received[3][kFrontLeft] == Approx(5).epsilon(kRounding));
  CHECK(r.ledger.electrical_input_J == Approx(4 * 10.5).epsilon(kRounding));
  CHECK(r.duration_s == Approx(0.1).epsilon(kRounding));
}
