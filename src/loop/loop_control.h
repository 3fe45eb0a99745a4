// One control step of the closed loop, shared by the profile's run (loop/closed_loop.h) and the
// vehicle that drives orders as they come (vehicle/vehicle_twin.h): the wheel-speed targets from a
// command, the feed-forward torques from the plan, the side controllers and motors (WheelDrive)
// into the plant.
#pragma once

#include "analytic/dynamics.h"
#include "analytic/skid_solution.h"
#include "config/run_config.h"
#include "loop/plant.h"
#include "loop/wheel_drive.h"
#include "results/run_result.h"
#include "trajectory/profile.h"

namespace amr {

// How the controller drives a plant.
struct LoopSetup {
  BackendId backend;
  // The controller's inverse model (16)-(21) for the feed-forward torques and wheel-speed targets.
  AnalyticParams feedforward;
  // Wheel-speed targets carry the side slip the extended model's friction asks (sideSlip,
  // dynamics.h) instead of the rolling kinematics (4)-(5): for a plant whose wheels slip.
  bool slip_targets = false;
  // The plant has soft contacts: the watchdog's contact bounds apply, and it settles for
  // settle_s [s] under motors holding still before the run (not part of the run).
  bool contact = false;
  double settle_s = 0;
};

class LoopControl {
 public:
  LoopControl(const RunConfig& cfg, const LoopSetup& setup);
  // One step of cfg.dt_s: wheel controllers → motors → the plant. The wheel-speed targets follow
  // `cmd` (tracking-corrected or not); the feed-forward follows the plan `ref` at the plan's
  // heading `ref_heading` [rad] (a slope's pull). Its Coulomb terms switch with sgn(ω), and a
  // tracker's small ω corrections would toggle the whole sliding moment (±0.42 N·m a motor here),
  // doubling the charge with no gain in tracking. Targets from the feed-forward model's
  // kinematics: the unicycle (4)-(5) with its track, or the extended model's side speeds, which
  // carry the slip that the contact law, the yaw accelerations and the centripetal load ask of
  // the friction.
  void step(Plant& plant, const DriverLimits& driver, const Command& cmd, const Command& ref,
            double ref_heading);
  const WheelDrive& drive() const { return drive_; }

 private:
  const RunConfig& cfg_;
  bool slip_targets_;
  AnalyticCoeffs ff_;
  WheelDrive drive_;  // the side controllers, the motors (model/drive_topology.h)
  SkidSolver slip_solver_;
  SideSlip slip_;              // the last solved step's, warm-starting the next
  SideSpeeds solved_rolling_;  // [rad/s] the rolling kinematics' wheel speeds at that step
  int unsolved_steps_ = 0;     // steps since it
};

}  // namespace amr
