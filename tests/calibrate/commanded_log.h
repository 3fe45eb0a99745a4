// Independent truth for the calibration (issue 30 item 1): a drive log made by a commanded run,
// not by the replay machinery the fit uses. The scenario, with known changed parameters, is run
// through the normal run path (runScenario, contact physics, its own controllers following the
// commanded profile, no pose tracking), and its logged time series is read through a sensor model
// as real sensors would give it: wheel encoders of a few thousand counts a turn differenced at the
// sample rate, a pose with millimetres of noise, current and battery sensors with their noise.
// Seeded; one continuous segment, as a robot's log is.
#pragma once

#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "calibrate/fit_parameters.h"
#include "common/angles.h"
#include "fit_test_helpers.h"
#include "io/drive_log.h"
#include "run/run_scenario.h"

namespace amr::test {

// What the sensors add (DESIGN.md, "Truth you did not make").
struct SensorModel {
  double rate_hz = 100;                  // every sensor sampled at this rate
  double encoder_counts_per_rev = 2048;  // a wheel's encoder; its count differenced each sample
  double position_m = 0.005;             // [m] σ of x, y (lidar/ICP)
  double yaw_rad = 0.005;                // [rad] σ of the heading
  double current_A = 0.020;              // [A] σ of a side's current sense
  double battery_V = 0.010;              // [V] σ of the battery voltage
  double battery_A = 0.020;              // [A] σ of the battery current
  unsigned seed = 1;
};

// The scenario with `values` for `params`, resolved as the loader resolves it.
inline Scenario scenarioWith(const Scenario& sc, const std::vector<const FitParameter*>& params,
                             const std::vector<double>& values) {
  ScenarioSpec t = caseSpec(sc);
  for (size_t i = 0; i < params.size(); ++i) params[i]->entry->assign(t, values[i]);
  return resolve(t);
}

// The commanded physics run of `truth`, every step logged (the encoders integrate the wheels'
// speeds over the steps).
inline BackendResult commandedPhysicsRun(Scenario truth) {
  truth.run.log_interval_s = truth.run.dt_s;
  truth.run.max_kept_log_rows = long(truth.run.profile.duration() / truth.run.dt_s) + 1000;
  RunOptions opt;
  opt.analytic_variants.clear();
  opt.physics = true;
  opt.physics_tracked = false;
  ScenarioRun run = runScenario(truth, opt);
  return std::move(run.results.at(0));
}

// The run's rows through the sensors into one segment. `nominal` is the robot as its owner knows
// it: the commands (cmd_v, cmd_w) go into side wheel speeds with its radius and track, as the
// log reader does.
inline LogSegment sensedLog(const BackendResult& run, const RunConfig& nominal,
                            const SensorModel& s) {
  const std::vector<LogRow>& rows = run.log;
  std::mt19937_64 rng(s.seed);
  std::normal_distribution<double> gauss(0.0, 1.0);
  std::uniform_real_distribution<double> phase(0.0, 1.0);
  // Each wheel's angle [rad], the trapezoid rule over the steps, and its encoder's count offset.
  std::array<std::vector<double>, kWheels> angle;
  std::array<double, kWheels> offset{};
  for (int k = 0; k < kWheels; ++k) {
    offset[k] = phase(rng);
    angle[k].assign(rows.size(), 0.0);
    for (size_t i = 1; i < rows.size(); ++i)
      angle[k][i] =
          angle[k][i - 1] + 0.5 * (rows[i].t_s - rows[i - 1].t_s) *
                                (rows[i].wheel_speed_rad_s[k] + rows[i - 1].wheel_speed_rad_s[k]);
  }
  const double per_rad = s.encoder_counts_per_rev / (2 * kPi);
  const auto count = [&](int k, size_t i) { return std::floor(angle[k][i] * per_rad + offset[k]); };
  const size_t every = size_t(std::lround(1.0 / (s.rate_hz * (rows[1].t_s - rows[0].t_s))));
  const double dt = double(every) * (rows[1].t_s - rows[0].t_s);

  LogSegment seg;
  seg.source = "commanded physics run";
  seg.first_line = 2;
  double yaw = rows[0].pose.theta_rad;  // unwrapped
  std::vector<double>* wheel[kWheels] = {&seg.wheel_fl_rad_s, &seg.wheel_fr_rad_s,
                                         &seg.wheel_rl_rad_s, &seg.wheel_rr_rad_s};
  for (size_t i = every; i < rows.size(); i += every) {
    const LogRow& r = rows[i];
    seg.t_s.push_back(r.t_s);
    double side[2] = {0, 0}, current[2] = {0, 0};
    for (int k = 0; k < kWheels; ++k) {
      const double w = (count(k, i) - count(k, i - every)) / (per_rad * dt);
      wheel[k]->push_back(w);
      side[isLeft(k) ? 0 : 1] += 0.5 * w;
      if (carriesMotor(nominal.drive, k)) current[isLeft(k) ? 0 : 1] += r.current_A[k];
    }
    seg.wheel_left_rad_s.push_back(side[0]);
    seg.wheel_right_rad_s.push_back(side[1]);
    const SideSpeeds cmd = wheelSpeedsFor(r.cmd_v_m_s, r.cmd_w_rad_s, nominal.robot.wheel_radius_m,
                                          nominal.robot.track_m);
    seg.cmd_left_rad_s.push_back(cmd.left_rad_s);
    seg.cmd_right_rad_s.push_back(cmd.right_rad_s);
    yaw += std::remainder(r.pose.theta_rad - yaw, 2 * kPi);
    seg.x_m.push_back(r.pose.x_m + s.position_m * gauss(rng));
    seg.y_m.push_back(r.pose.y_m + s.position_m * gauss(rng));
    seg.yaw_rad.push_back(yaw + s.yaw_rad * gauss(rng));
    seg.current_left_A.push_back(current[0] + s.current_A * gauss(rng));
    seg.current_right_A.push_back(current[1] + s.current_A * gauss(rng));
    seg.battery_V.push_back(r.battery_voltage_V + s.battery_V * gauss(rng));
    seg.battery_A.push_back(r.battery_current_A + s.battery_A * gauss(rng));
  }
  return seg;
}

// The smooth route (worlds/route_smooth_turns.yaml: 20 m, 8 tight turns, 70 s at 0.3 m/s) as the
// robot the owner knows, and the same robot with `values` for `params`, driven in contact
// physics and sensed with the default SensorModel.
inline const Scenario& smoothRoute() {
  static const Scenario sc = loadScenario(AMRTWIN_SOURCE_DIR "/worlds/route_smooth_turns.yaml");
  return sc;
}

inline LogSegment smoothRouteLog(const std::vector<const FitParameter*>& params,
                                 const std::vector<double>& values, unsigned seed) {
  SensorModel s;
  s.seed = seed;
  return sensedLog(commandedPhysicsRun(scenarioWith(smoothRoute(), params, values)),
                   smoothRoute().run, s);
}

// The smooth route on a floor of grip 0.8 (the scenario's 1.0), seed 7: the log issue 30 fitted
// to 0.273 ± 0.004.
inline const LogSegment& gripLog() {
  static const LogSegment log = smoothRouteLog(named({"floor.lateral_friction"}), {0.8}, 7);
  return log;
}

}  // namespace amr::test
