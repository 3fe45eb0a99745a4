// The ledger's bookkeeping (sim/run_accumulator.h) fed by hand: each sink against figures worked
// out in the comments, so a sink summed with a wrong sign, a wrong speed or twice shows here and
// not only as a residual of a whole run.
#include <catch2/catch.hpp>

#include "../config/hand_twin.h"
#include "results/run_accumulator.h"

using namespace amr;

namespace {
// The sums are a handful of products of round numbers: rounding only.
constexpr double kSumRounding = 1e-12;

// Two steps of 0.1 s on the hand twin's motor (Ra 1 Ω, Ke 0.5 V·s/rad), La 10 mH so the magnetic
// energy counts, logged every 2 steps: one row, at 0.2 s.
RunConfig twoSteps() {
  RunConfig c = test::handTwin();
  c.motor.La_H = 0.01;
  c.dt_s = 0.1;
  c.log_interval_s = 0.2;
  c.profile = Profile{};
  c.profile.append(0.2, 0.4, 0, 0, 0);
  return c;
}

WheelStep wheel(double w, double i0, double i_end, double i_mean, double i2_mean, double tau,
                double V) {
  WheelStep s;
  s.w_rad_s = w;
  s.i0_A = i0;
  s.motor = {i_end, i_mean, i2_mean, tau};
  s.command.V = V;
  return s;
}

// Step 1, driving: 4 rad/s, the current 0 → 2 A (mean 1.5, mean square 2.5), 0.6 N·m, 6 V.
// Step 2, braking: 4 rad/s, 2 → −1 A (mean −0.5, mean square 1), −0.3 N·m, 1 V.
const WheelStep kDrive = wheel(4, 0, 2, 1.5, 2.5, 0.6, 6);
const WheelStep kBrake = wheel(4, 2, -1, -0.5, 1, -0.3, 1);

std::array<WheelStep, kWheels> all(const WheelStep& s) { return {s, s, s, s}; }

struct Fed {
  RunConfig cfg;
  RunAccumulator acc;
  MissionClock clock;
  explicit Fed(const RunConfig& c) : cfg(c), acc(cfg, BackendId{}), clock(cfg) {}
  // Step s with the robot at (0.03, 0.04) against a command at the origin, 0.4 m/s.
  void step(long s, const std::array<WheelStep, kWheels>& wheels) {
    REQUIRE(clock.begin(s, acc.batteryEmpty(), acc.soc()));
    acc.step(static_cast<double>(s) * cfg.dt_s, clock, Pose2{}, Pose2{0.03, 0.04, 0}, 0.4, 0,
             wheels);
  }
};
}  // namespace

TEST_CASE("ledger: each motor sink over a driving and a braking step, a motor a wheel") {
  Fed f(twoSteps());
  f.step(0, all(kDrive));
  f.step(1, all(kBrake));
  const BackendResult r = f.acc.finish(Pose2{0.03, 0.04, 0}, Pose2{});
  const EnergyLedger& L = r.ledger;
  // Electrical V·i_mean·dt: 6·1.5·0.1 = 0.9 J, then 1·(−0.5)·0.1 = −0.05 J; four motors: 3.4 J.
  CHECK(L.electrical_input_J == Approx(3.4).margin(kSumRounding));
  // Copper Ra·i2_mean·dt: 1·2.5·0.1 + 1·1·0.1 = 0.35 J a motor: 1.4 J.
  CHECK(L.copper_loss_J == Approx(1.4).margin(kSumRounding));
  // Magnetic ½·La·(i_end² − i0²): 0.005·(4 − 0) + 0.005·(1 − 4) = 0.005 J a motor: 0.02 J.
  CHECK(L.magnetic_energy_change_J == Approx(0.02).margin(kSumRounding));
  // Gear (Ke·ω·i_mean − τ·ω)·dt: (3 − 2.4)·0.1 + (−1 + 1.2)·0.1 = 0.08 J a motor: 0.32 J.
  CHECK(L.gear_friction_loss_J == Approx(0.32).margin(kSumRounding));
  // Wheel work τ·ω·dt: 2.4·0.1 − 1.2·0.1 = 0.12 J a motor: 0.48 J. The motor side closes:
  // 3.4 = 1.4 + 0.02 + 0.32 + 0.48 + the robot's share (nothing fed here: 0.48 J left over).
  CHECK(L.wheel_work_J == Approx(0.48).margin(kSumRounding));
  // The bus: 36 W drawn for 0.1 s, then 2 W returned for 0.1 s.
  CHECK(L.battery_drawn_J == Approx(3.6).margin(kSumRounding));
  CHECK(L.regenerated_J == Approx(0.2).margin(kSumRounding));
  // An ideal 12 V bus: charge = energy / 12 V.
  CHECK(r.charge_Ah == Approx(3.6 / 12 / 3600).epsilon(kSumRounding));
  CHECK(r.regenerated_Ah == Approx(0.2 / 12 / 3600).epsilon(kSumRounding));
  CHECK(r.net_charge_Ah == Approx(3.4 / 12 / 3600).epsilon(kSumRounding));
  CHECK(r.energy_Wh == Approx(3.6 / 3600).epsilon(kSumRounding));
  CHECK_FALSE(r.battery.present);
  // Peaks: |i_end| 2 A; the bus 36 W / 12 V = 3 A.
  CHECK(r.peak_motor_current_A == 2);
  CHECK(r.peak_battery_current_A == Approx(3).epsilon(kSumRounding));
  // The paper's ∫(|τ_left| + |τ_right|) dt, a side the sum of its two wheels: (1.2 + 1.2)·0.1 +
  // (0.6 + 0.6)·0.1 = 0.36 N·m·s; its "current" that over 0.32 N·m/A.
  CHECK(r.paper_integrated_torque_Nms == Approx(0.36).epsilon(kSumRounding));
  CHECK(r.paper_current_figure_As == Approx(0.36 / 0.32).epsilon(kSumRounding));
  // 0.4 m/s for 0.2 s; 0.05 m off the command at both steps (a 3-4-5 triangle).
  CHECK(r.distance_m == Approx(0.08).epsilon(kSumRounding));
  CHECK(r.path_deviation_rms_m == Approx(0.05).epsilon(kSumRounding));
  CHECK(r.final_pose_error_m == Approx(0.05).epsilon(kSumRounding));
  CHECK(r.duration_s == Approx(0.2).epsilon(kSumRounding));
  // One log row, at the second step's end, holding that step.
  REQUIRE(r.log.size() == 1);
  const LogRow& row = r.log[0];
  CHECK(row.t_s == Approx(0.2).epsilon(kSumRounding));
  CHECK(row.cmd_v_m_s == 0.4);
  CHECK(row.torque_Nm[kRearRight] == -0.3);
  CHECK(row.current_A[kFrontLeft] == -1);
  CHECK(row.voltage_V[kFrontRight] == 1);
  CHECK(row.battery_current_A == Approx(-2.0 / 12).epsilon(kSumRounding));
  CHECK(row.charge_drawn_Ah == Approx(3.6 / 12 / 3600).epsilon(kSumRounding));
}

TEST_CASE("ledger: a motor a side counts each motor once, at the mean of its side's wheels") {
  RunConfig c = twoSteps();
  c.drive = DriveTopology::PerSide;
  Fed f(c);
  // The front wheels at 3 rad/s, the rear at 5: the motor turns at their mean, 4 rad/s, and gives
  // the first step's figures again, for two motors now. The rear wheels' own motor figures
  // (10 times larger) are the front motor's repeated in a real run: never counted.
  std::array<WheelStep, kWheels> w = all(kDrive);
  for (int k : {kFrontLeft, kFrontRight}) w[k].w_rad_s = 3;
  for (int k : {kRearLeft, kRearRight}) w[k] = wheel(5, 0, 20, 15, 250, 6, 60);
  f.step(0, w);
  const EnergyLedger L = f.acc.finish(Pose2{}, Pose2{}).ledger;
  CHECK(L.electrical_input_J == Approx(2 * 0.9).epsilon(kSumRounding));
  // At 4 rad/s: Ke·ω·i_mean = 3 W, τ·ω = 2.4 W (at 3 rad/s it would be 2.25 and 1.8 W).
  CHECK(L.gear_friction_loss_J == Approx(2 * 0.06).epsilon(kSumRounding));
  CHECK(L.wheel_work_J == Approx(2 * 0.24).epsilon(kSumRounding));
  CHECK(L.copper_loss_J == Approx(2 * 0.25).epsilon(kSumRounding));
}

TEST_CASE("ledger: saturation intervals open, extend and close per wheel and kind") {
  RunConfig c = twoSteps();
  c.profile = Profile{};
  c.profile.append(0.3, 0.4, 0, 0, 0);
  Fed g(c);
  // Front left at its voltage limit in steps 0 and 1, free in step 2; rear right current limited
  // in step 2 only (open at the end).
  std::array<WheelStep, kWheels> s0 = all(kDrive), s2 = all(kDrive);
  s0[kFrontLeft].command.voltage_saturated = true;
  s2[kRearRight].command.current_limited = true;
  g.step(0, s0);
  g.step(1, s0);
  g.step(2, s2);
  const BackendResult r = g.acc.finish(Pose2{}, Pose2{});
  REQUIRE(r.saturation.size() == 2);
  CHECK(r.saturation[0].wheel == kFrontLeft);
  CHECK(r.saturation[0].kind == "voltage");
  CHECK(r.saturation[0].t_start_s == 0);
  CHECK(r.saturation[0].t_end_s == Approx(0.2).epsilon(kSumRounding));
  CHECK(r.saturation[1].wheel == kRearRight);
  CHECK(r.saturation[1].kind == "current");
  CHECK(r.saturation[1].t_start_s == Approx(0.2).epsilon(kSumRounding));
  CHECK(r.saturation[1].t_end_s == Approx(0.3).epsilon(kSumRounding));
  // What each cost the route: the pose stands 0.05 m off the commanded one from the first step's
  // end (at the start, on it): the first interval saw that growth, the second none.
  CHECK(r.saturation[0].error_growth_m == Approx(0.05));
  CHECK(r.saturation[1].error_growth_m == 0);
  CHECK(r.saturation[0].heading_growth_rad == 0);  // the heading stays on the commanded one
  REQUIRE_FALSE(r.warnings.empty());  // 0.05 m is more than the route's tolerance would see
  CHECK(r.warnings[0].kind == "motor_saturation");
}

TEST_CASE("ledger: the battery's side, standby and a refused regeneration") {
  // A cell bank with a flat 12 V OCV and R0 0.5 Ω, 1 Ah; a mission with 11.5 W of standby
  // electronics; the driver burns regeneration in a brake resistor.
  RunConfig c = twoSteps();
  c.battery.accepts_regeneration = false;
  c.battery.model.ideal = false;
  c.battery.model.name = "flat";
  c.battery.model.ocv_soc = {0, 1};
  c.battery.model.ocv_V = {12, 12};
  c.battery.model.R0_ohm = 0.5;
  c.battery.model.capacity_Ah = 1;
  c.battery.model.cutoff_V = 0;
  c.mission.enabled = true;
  c.mission.repeat = 1;
  c.mission.standby_W = 11.5;
  Fed f(c);
  CHECK(f.acc.driver().supply_V == 12);  // at rest: the OCV
  // Step 1: four motors at 5.25 V and 0.5 A: 10.5 W + 11.5 W standby = 22 W. The current I from
  // (12 − 0.5·I)·I = 22: I = 2 A at 11 V.
  f.step(0, all(wheel(4, 0, 0.5, 0.5, 0.25, 0.2, 5.25)));
  CHECK(f.acc.driver().supply_V == Approx(11).epsilon(kSumRounding));  // the driver's supply now
  // Step 2: the motors return 4 W, refused (burnt); the standby alone: (12 − 0.5·I)·I = 11.5,
  // I = 1 A at 11.5 V.
  f.step(1, all(wheel(4, 0.5, -0.5, -0.5, 0.25, -0.2, 2)));
  const BackendResult r = f.acc.finish(Pose2{}, Pose2{});
  const EnergyLedger& L = r.ledger;
  CHECK(L.brake_resistor_J == Approx(0.4).epsilon(kSumRounding));
  CHECK(L.standby_J == Approx(2.3).epsilon(kSumRounding));
  // R0·I²·dt: 0.5·(4 + 1)·0.1 J; OCV·I·dt: 12·(2 + 1)·0.1 J.
  CHECK(L.battery_internal_loss_J == Approx(0.25).epsilon(kSumRounding));
  CHECK(L.battery_chemical_J == Approx(3.6).epsilon(kSumRounding));
  CHECK(L.electrical_input_J == Approx(1.05 - 0.4).epsilon(kSumRounding));
  // The battery side closes: 3.6 = 0.25 + 2.3 + 0.4 + 0.65.
  CHECK(L.batteryResidual_J() == Approx(0).margin(kSumRounding));
  const BatteryReport& B = r.battery;
  CHECK(B.present);
  CHECK(B.terminal_J == Approx((11 * 2 + 11.5 * 1) * 0.1).epsilon(kSumRounding));
  CHECK(B.voltage_start_V == 12);
  CHECK(B.min_voltage_V == Approx(11).epsilon(kSumRounding));
  CHECK(B.soc_end == Approx(1 - 0.3 / 3600).epsilon(kSumRounding));
  // The battery's own current: 0.3 A·s drawn, 3.35 J at its terminals.
  CHECK(r.charge_Ah == Approx(0.3 / 3600).epsilon(kSumRounding));
  CHECK(r.net_charge_Ah == Approx(0.3 / 3600).epsilon(kSumRounding));
  CHECK(r.energy_Wh == Approx(3.35 / 3600).epsilon(kSumRounding));
  // What the motors returned, burnt or not: 4 W at the 11.5 V terminals for 0.1 s.
  CHECK(r.regenerated_Ah == Approx(4 / 11.5 * 0.1 / 3600).epsilon(kSumRounding));
  CHECK(r.peak_battery_current_A == Approx(2).epsilon(kSumRounding));
  // The two steps were the mission's drive: delivered, and recorded at its end.
  CHECK(B.missions_completed == 1);
  REQUIRE(B.missions.size() == 1);
  CHECK(B.missions[0].t_end_s == Approx(0.2).epsilon(kSumRounding));
  CHECK(B.missions[0].energy_Wh == Approx(3.35 / 3600).epsilon(kSumRounding));
  CHECK(B.missions[0].min_voltage_V == Approx(11).epsilon(kSumRounding));
}

TEST_CASE("ledger: log spacing and the rows kept in memory") {
  RunConfig c = test::handTwin();  // 10 steps of 10 ms, a row every 50 ms: 2 rows
  LogSpacing s = logSpacing(c);
  CHECK(s.log_every_steps == 5);
  CHECK(s.rows == 2);
  CHECK(s.keep_every_rows == 1);
  c.log_interval_s = 0.01;  // 10 rows, 3 kept in memory: every 4th (ceil(10 / 3))
  c.max_kept_log_rows = 3;
  s = logSpacing(c);
  CHECK(s.rows == 10);
  CHECK(s.keep_every_rows == 4);
  c.log_time_series = false;
  CHECK(logSpacing(c).rows == 0);
}
