// The one closed loop every backend runs: the commanded profile (on the mission clock) → the
// optional pose tracker → one wheel-speed controller a side (feed-forward from an inverse model,
// eqs (16)-(21), plus PI) → the DC motors (12)-(13) → a Plant (loop/plant.h) → the shared
// accounting (RunAccumulator) and the watchdog (StateCheck). What differs between two backends'
// results is then the plant alone.
#pragma once

#include <array>
#include <functional>
#include <string>

#include "config/run_config.h"
#include "loop/loop_control.h"
#include "loop/plant.h"
#include "results/run_result.h"

namespace amr {

// The state at the end of one step, for measurements the run's figures do not hold (the
// skidpad's steady circles, run/skidpad.h).
struct StepSample {
  double t_s;  // the step's end
  Twist twist;
  // Per wheel: its speed, the motor torque at its axle and its motor's V·i over the step, a
  // per-side motor's torque and power split half to each wheel (sums over wheels hold).
  std::array<double, kWheels> wheel_speed_rad_s, motor_torque_Nm;  // [rad/s], [N·m]
  std::array<double, kWheels> electrical_W;                        // [W]
};
using StepObserver = std::function<void(const StepSample&)>;

BackendResult runClosedLoop(const RunConfig& cfg, Plant& plant, const LoopSetup& setup,
                            const StepObserver& observe = nullptr);

}  // namespace amr
