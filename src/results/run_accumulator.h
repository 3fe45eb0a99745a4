// The bookkeeping every backend shares, fed once per step: battery power and charge, peak
// currents, the motor half of the energy ledger, saturation intervals, the paper's integrated
// torque, tracking error against the commanded pose, and the decimated log.
#pragma once

#include <array>
#include <chrono>

#include "battery/battery.h"
#include "config/mission_clock.h"
#include "config/run_config.h"
#include "motor/dc_motor.h"
#include "results/run_result.h"

namespace amr {

// Wheel k's step: its speed, and the motor that drives it (per side, the rear wheel's repeats the
// motor filed under the side's front wheel: model/drive_topology.h).
struct WheelStep {
  double w_rad_s = 0;  // wheel speed over the step
  double i0_A = 0;     // current at the step start
  MotorIntegrator::Step motor{};
  VoltageCommand command;  // the voltage applied, with its limit flags
};

// [rad/s] the output-shaft speed of the motor filed under wheel k (carriesMotor(drive, k)): the
// wheel's, or per side the mean of the side's two wheels, which its chain drives (the motor's
// torque splits over them, so its power is τ·(ω_front + ω_rear)/2).
double motorSpeed(DriveTopology drive, const std::array<WheelStep, kWheels>& wheels, int k);

// Steps between logged rows, and logged rows between the rows the run keeps in memory (1 unless
// the log has more rows than cfg.max_kept_log_rows); with the number of logged rows.
struct LogSpacing {
  long log_every_steps = 1, keep_every_rows = 1, rows = 0;
};
LogSpacing logSpacing(const RunConfig& cfg);

class RunAccumulator {
 public:
  RunAccumulator(const RunConfig& cfg, const BackendId& backend);

  // What the driver may apply in the next step: its supply is the battery's terminal voltage.
  // The one place the supply voltage enters the wheel controllers.
  DriverLimits driver() const {
    DriverLimits d = cfg_.driver;
    if (!cfg_.battery.model.ideal) d.supply_V = battery_.terminalVoltage();
    return d;
  }
  // The battery stayed below its cutoff voltage for the BMS's delay (or its charge is spent).
  bool batteryEmpty() const { return empty_; }
  double soc() const { return battery_.soc(); }

  // One step [t, t+dt] of the clock's mission; pose/v/w are the robot's at the step end,
  // cmd_pose the commanded pose.
  void step(double t, const MissionClock& clock, const Pose2& cmd_pose, const Pose2& pose, double v,
            double w, const std::array<WheelStep, kWheels>& wheels);
  BackendResult& result() { return r_; }
  // Closes open saturation intervals and fills the figures derived at the end; the result is
  // moved out.
  BackendResult finish(const Pose2& final_pose, const Pose2& cmd_end_pose);

 private:
  const RunConfig& cfg_;
  BackendResult r_;
  Battery battery_;
  bool accounting_, empty_ = false;
  double below_cutoff_s_ = 0, mission_min_V_ = 0, drawn_As_ = 0, regen_As_ = 0, net_As_ = 0,
         drawn_J_ = 0, last_I_A_ = 0;
  std::chrono::steady_clock::time_point started_;
  double progress_shown_s_ = 0;  // wall time of the last progress line; 0: none yet
  void stepBattery(double t, double bus_W, const MissionClock& clock);
  void showProgress(double t_end, const MissionClock& clock);
  double dt_;
  long steps_ = 0, log_every_ = 1, logged_ = 0, keep_every_ = 1;  // keep_every_: of the logged rows
  double sq_dev_sum_ = 0;
  // Arrival: the goal (the commanded end pose), its tolerance, and the end of the last step spent
  // outside it; the last step's speeds.
  Pose2 goal_;
  double goal_tol2_m2_ = 0, goal_cos_tol_ = 1, outside_until_s_ = 0, last_v_ = 0, last_w_ = 0;
  std::array<int, kWheels> open_voltage_{}, open_current_{};  // index+1 of an open interval, or 0
  // [m], [rad] the distance and heading difference to the commanded pose at the last step's end,
  // and at each open interval's start (voltage, current).
  double last_dev_m_ = 0, last_dev_rad_ = 0;
  std::array<std::array<double, kWheels>, 2> open_dev_m_{}, open_dev_rad_{};
  // dev_m, dev_rad: those at this step's end.
  void track(int wheel, bool on, const char* kind, std::array<int, kWheels>& open, double t,
             double dev_m, double dev_rad);
};

}  // namespace amr
