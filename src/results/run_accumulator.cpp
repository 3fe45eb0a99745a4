#include "results/run_accumulator.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "common/angles.h"
#include "results/log_spool.h"
#include "trajectory/commanded_path.h"

namespace amr {

namespace {
constexpr double kSecondsPerHour = 3600.0;
constexpr double kProgressAfter_s = 3.0;  // [s] of wall time: shorter runs show no progress
constexpr double kProgressEvery_s = 0.5;  // [s] between progress lines
}  // namespace

LogSpacing logSpacing(const RunConfig& cfg) {
  LogSpacing s;
  if (!cfg.log_time_series) {  // a step count never reached: no row
    s.log_every_steps = std::numeric_limits<long>::max();
    return s;
  }
  s.log_every_steps = std::max(1L, std::lround(cfg.log_interval_s / cfg.dt_s));
  s.rows = std::lround(plannedDuration(cfg) / cfg.dt_s) / s.log_every_steps;
  const long kept_max = std::max(1L, cfg.max_kept_log_rows);
  if (s.rows > kept_max) s.keep_every_rows = (s.rows + kept_max - 1) / kept_max;
  return s;
}

double motorSpeed(DriveTopology drive, const std::array<WheelStep, kWheels>& wheels, int k) {
  if (drive == DriveTopology::PerWheel) return wheels[k].w_rad_s;
  const int rear = isLeft(k) ? kRearLeft : kRearRight;
  return 0.5 * (wheels[k].w_rad_s + wheels[rear].w_rad_s);
}

RunAccumulator::RunAccumulator(const RunConfig& cfg, const BackendId& backend)
    : cfg_(cfg),
      battery_(cfg.battery.model, cfg.driver.supply_V, cfg.dt_s),
      accounting_(batteryAccounting(cfg)),
      dt_(cfg.dt_s) {
  r_.id = backend;
  r_.backend = backend.name();
  started_ = std::chrono::steady_clock::now();
  BatteryReport& B = r_.battery;
  B.present = accounting_;
  B.model = cfg.battery.model.name;
  B.soc_start = battery_.soc();
  B.voltage_start_V = B.min_voltage_V = mission_min_V_ = battery_.terminalVoltage();
  const LogSpacing spacing = logSpacing(cfg);
  log_every_ = spacing.log_every_steps;
  keep_every_ = spacing.keep_every_rows;
  if (keep_every_ > 1) r_.full_log = std::make_shared<LogSpool>();
  r_.log.reserve(static_cast<size_t>(spacing.rows / keep_every_) + 2);
  goal_ = integrateCommand(cfg.profile, cfg.start, dt_);
  const GoalTolerance tol = goalTolerance(cfg.robot);
  goal_tol2_m2_ = tol.position_m * tol.position_m;
  goal_cos_tol_ = std::cos(tol.heading_rad);
}

void RunAccumulator::track(int k, bool on, const char* kind, std::array<int, kWheels>& open,
                           double t, double dev_m, double dev_rad) {
  const int which = &open == &open_voltage_ ? 0 : 1;
  if (on && !open[k]) {
    r_.saturation.push_back({k, kind, t, t + dt_, std::max(0.0, dev_m - last_dev_m_),
                             std::max(0.0, dev_rad - last_dev_rad_)});
    open_dev_m_[which][k] = last_dev_m_;
    open_dev_rad_[which][k] = last_dev_rad_;
    open[k] = static_cast<int>(r_.saturation.size());
  } else if (on) {
    SaturationInterval& s = r_.saturation[open[k] - 1];
    s.t_end_s = t + dt_;
    s.error_growth_m = std::max(s.error_growth_m, dev_m - open_dev_m_[which][k]);
    s.heading_growth_rad = std::max(s.heading_growth_rad, dev_rad - open_dev_rad_[which][k]);
  } else {
    open[k] = 0;
  }
}

void RunAccumulator::stepBattery(double t, double bus_W, const MissionClock& clock) {
  EnergyLedger& L = r_.ledger;
  BatteryReport& B = r_.battery;
  const bool refused = !cfg_.battery.accepts_regeneration && bus_W < 0;
  if (refused) L.brake_resistor_J -= bus_W * dt_;
  const double standby_W = cfg_.mission.standby_W;
  L.standby_J += standby_W * dt_;
  const double P = (refused ? 0.0 : bus_W) + standby_W;
  const BatteryStep b = battery_.step(P);
  L.battery_chemical_J += b.chemical_J;
  L.battery_internal_loss_J += b.heat_J + b.polarisation_J + b.charge_loss_J;
  B.heat_J += b.heat_J;
  B.polarisation_J += b.polarisation_J;
  B.charge_loss_J += b.charge_loss_J;
  B.terminal_J += b.V_terminal_V * b.I_A * dt_;
  last_I_A_ = b.I_A;
  drawn_As_ += std::max(b.I_A, 0.0) * dt_;
  net_As_ += b.I_A * dt_;
  if (bus_W < 0) regen_As_ -= bus_W / b.V_terminal_V * dt_;
  drawn_J_ += std::max(P, 0.0) * dt_;
  const double V = battery_.terminalVoltage();
  B.min_voltage_V = std::min(B.min_voltage_V, V);
  mission_min_V_ = std::min(mission_min_V_, V);
  const BatteryParams& m = cfg_.battery.model;
  if (!m.ideal) {
    below_cutoff_s_ = V < m.cutoff_V ? below_cutoff_s_ + dt_ : 0.0;
    // The delay counted in steps: a sum of dt_ falls short of it by rounding.
    const bool cut = below_cutoff_s_ >= m.cutoff_delay_s - 0.5 * dt_;
    if (b.collapsed || cut || battery_.soc() <= 0) {
      B.collapsed = B.collapsed || b.collapsed;
      empty_ = B.emptied = true;
      B.time_to_empty_s = t + dt_;
    }
  }
  if (clock.driving() && clock.driveEnds()) ++B.missions_completed;
  if (clock.periodEnds()) {
    B.missions.push_back({t + dt_, battery_.soc(), B.terminal_J / kSecondsPerHour, mission_min_V_});
    mission_min_V_ = V;
  }
}

void RunAccumulator::showProgress(double t_end, const MissionClock& clock) {
  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - started_).count();
  if (wall < kProgressAfter_s || wall - progress_shown_s_ < kProgressEvery_s) return;
  progress_shown_s_ = wall;
  std::fprintf(stderr, "\r%s %s: %.2f of %.2f h simulated, mission %d", cfg_.name.c_str(),
               r_.backend.c_str(), t_end / kSecondsPerHour, plannedDuration(cfg_) / kSecondsPerHour,
               clock.mission() + 1);
  if (!cfg_.battery.model.ideal)
    std::fprintf(stderr, ", SoC %.1f %%, %.2f V", 100 * battery_.soc(), battery_.terminalVoltage());
  std::fprintf(stderr, "   ");
  std::fflush(stderr);
}

void RunAccumulator::step(double t, const MissionClock& clock, const Pose2& cmd_pose,
                          const Pose2& pose, double v, double w,
                          const std::array<WheelStep, kWheels>& wheels) {
  const Command& cmd = clock.start();
  const MotorParams& m = cfg_.motor;
  EnergyLedger& L = r_.ledger;
  double bus_W = 0, tau_left = 0, tau_right = 0;
  // The exponential is monotonic within a step: its extremes are at the ends, and each step's
  // start is the previous step's end (the first starts at rest).
  double peak_A = r_.peak_motor_current_A;
  const double dx = pose.x_m - cmd_pose.x_m, dy = pose.y_m - cmd_pose.y_m;
  const double dev_m = std::sqrt(dx * dx + dy * dy);
  const double dev_rad = std::abs(wrapAngle(pose.theta_rad - cmd_pose.theta_rad));
  for (int k = 0; k < kWheels; ++k) {
    if (!carriesMotor(cfg_.drive, k)) continue;  // the motors, each once
    const WheelStep& s = wheels[k];
    const double w_motor = motorSpeed(cfg_.drive, wheels, k);
    const double P_el = s.command.V * s.motor.i_mean_A;
    const double P_emf = m.Ke_V_s_per_rad * w_motor * s.motor.i_mean_A;
    const double P_mech = s.motor.torque_Nm * w_motor;
    bus_W += P_el;
    L.electrical_input_J += P_el * dt_;
    L.copper_loss_J += m.Ra_ohm * s.motor.i2_mean_A2 * dt_;
    L.magnetic_energy_change_J +=
        0.5 * m.La_H * (s.motor.i_end_A * s.motor.i_end_A - s.i0_A * s.i0_A);
    L.gear_friction_loss_J += (P_emf - P_mech) * dt_;
    L.wheel_work_J += P_mech * dt_;
    peak_A = std::max(peak_A, std::abs(s.motor.i_end_A));
    (isLeft(k) ? tau_left : tau_right) += s.motor.torque_Nm;
    if (s.command.voltage_saturated || open_voltage_[k])
      track(k, s.command.voltage_saturated, "voltage", open_voltage_, t, dev_m, dev_rad);
    if (s.command.current_limited || open_current_[k])
      track(k, s.command.current_limited, "current", open_current_, t, dev_m, dev_rad);
  }
  r_.peak_motor_current_A = peak_A;
  // The driver is an ideal PWM stage: battery current = bus power / supply voltage.
  const double Vs = cfg_.driver.supply_V;
  if (bus_W >= 0)
    L.battery_drawn_J += bus_W * dt_;
  else
    L.regenerated_J += -bus_W * dt_;
  if (accounting_) stepBattery(t, bus_W, clock);
  const double battery_A = accounting_ ? last_I_A_ : bus_W / Vs;
  r_.peak_battery_current_A = std::max(r_.peak_battery_current_A, battery_A);
  r_.paper_integrated_torque_Nms += (std::abs(tau_left) + std::abs(tau_right)) * dt_;
  r_.distance_m += std::abs(v) * dt_;
  sq_dev_sum_ += dx * dx + dy * dy;
  last_dev_m_ = dev_m;
  last_dev_rad_ = dev_rad;
  const double gx = pose.x_m - goal_.x_m, gy = pose.y_m - goal_.y_m;
  if (gx * gx + gy * gy > goal_tol2_m2_ ||
      std::cos(pose.theta_rad - goal_.theta_rad) < goal_cos_tol_)  // only near the goal
    outside_until_s_ = t + dt_;
  last_v_ = v;
  last_w_ = w;
  ++steps_;
  if (cfg_.show_progress && (steps_ & 8191) == 0) showProgress(t + dt_, clock);

  if (steps_ % log_every_ == 0) {
    LogRow row{};
    row.t_s = t + dt_;
    row.cmd_v_m_s = cmd.v_m_s;
    row.cmd_w_rad_s = cmd.w_rad_s;
    row.pose = pose;
    row.v_m_s = v;
    row.w_rad_s = w;
    for (int k = 0; k < kWheels; ++k) {
      row.wheel_speed_rad_s[k] = wheels[k].w_rad_s;
      row.torque_Nm[k] = wheels[k].motor.torque_Nm;
      row.current_A[k] = wheels[k].motor.i_end_A;
      row.voltage_V[k] = wheels[k].command.V;
    }
    row.battery_current_A = battery_A;
    row.charge_drawn_Ah =
        accounting_ ? drawn_As_ / kSecondsPerHour : L.battery_drawn_J / Vs / kSecondsPerHour;
    row.energy_drawn_Wh = (accounting_ ? drawn_J_ : L.battery_drawn_J) / kSecondsPerHour;
    row.soc = battery_.soc();
    row.battery_voltage_V = battery_.terminalVoltage();
    if (r_.full_log) r_.full_log->append(row);
    if (logged_++ % keep_every_ == 0) r_.log.push_back(row);
  }
}

BackendResult RunAccumulator::finish(const Pose2& final_pose, const Pose2& cmd_end) {
  r_.final_pose = final_pose;
  const double Vs = cfg_.driver.supply_V;
  const EnergyLedger& L = r_.ledger;
  r_.duration_s = static_cast<double>(steps_) * dt_;
  if (accounting_) {  // the battery's own current and terminal energy, the standby included
    r_.charge_Ah = drawn_As_ / kSecondsPerHour;
    r_.regenerated_Ah = regen_As_ / kSecondsPerHour;
    r_.net_charge_Ah = net_As_ / kSecondsPerHour;
    r_.energy_Wh = drawn_J_ / kSecondsPerHour;
    BatteryReport& B = r_.battery;
    B.soc_end = battery_.soc();
    B.voltage_end_V = battery_.terminalVoltage();
  } else {
    r_.charge_Ah = L.battery_drawn_J / Vs / kSecondsPerHour;
    r_.regenerated_Ah = L.regenerated_J / Vs / kSecondsPerHour;
    r_.net_charge_Ah = r_.charge_Ah - (cfg_.battery.accepts_regeneration ? r_.regenerated_Ah : 0.0);
    r_.energy_Wh = L.battery_drawn_J / kSecondsPerHour;
  }
  if (progress_shown_s_ > 0) std::fputc('\n', stderr);
  r_.regenerated_Wh = L.regenerated_J / kSecondsPerHour;
  r_.paper_current_figure_As = r_.paper_integrated_torque_Nms / cfg_.paper_torque_constant_Nm_per_A;
  r_.final_pose_error_m =
      std::hypot(r_.final_pose.x_m - cmd_end.x_m, r_.final_pose.y_m - cmd_end.y_m);
  r_.final_heading_error_rad = std::remainder(r_.final_pose.theta_rad - cmd_end.theta_rad, 2 * kPi);
  r_.path_deviation_rms_m = steps_ ? std::sqrt(sq_dev_sum_ / static_cast<double>(steps_)) : 0.0;
  r_.arrived = outside_until_s_ < r_.duration_s - 0.5 * dt_;  // the last step ended inside
  r_.arrival_time_s = r_.arrived ? outside_until_s_ : 0.0;
  r_.final_speed_m_s = last_v_;
  r_.final_yaw_rate_rad_s = last_w_;
  judgeRun(cfg_, r_);
  return std::move(r_);
}

}  // namespace amr
