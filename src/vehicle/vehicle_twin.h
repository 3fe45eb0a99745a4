// The twin a vehicle drives (vehicle/vehicle.h): one plant (the analytic model or Bullet) stepped
// one dt at a time through the run's own control step (loop/loop_control.h) and the battery model,
// so that an order driven here costs what `amrtwin run` says it costs. It follows one commanded
// profile at a time, started from wherever the robot stands; it can brake out of one at the
// limits (a pause, a cancel), and charge while it stands.
#pragma once

#include <memory>
#include <optional>

#include "battery/battery.h"
#include "config/run_config.h"
#include "loop/loop_control.h"
#include "loop/plant.h"
#include "trajectory/route.h"

namespace amr {

enum class TwinBackend { Analytic, Physics };

class VehicleTwin {
 public:
  // cfg: the scenario's run (its start pose is where the robot stands); a physics plant settles
  // for physics.settle_s before time 0. `charge_current_A`: what a charger returns (> 0).
  VehicleTwin(const RunConfig& cfg, TwinBackend backend, double charge_current_A);

  void step();                                                             // one dt
  double time() const { return static_cast<double>(steps_) * cfg_.dt_s; }  // [s] since start

  // Follows `p` from now on, its commanded pose starting at the robot's pose.
  void follow(Profile p);
  // Ends the plan with a stop from the present command at the limits' accelerations.
  void brake(const MotionLimits& lim);
  // [s] how far into the plan; the plan's commanded pose now.
  // (Counted in steps, as the run's clock: the plan's time is then the run's, bit for bit.)
  double planTime() const { return static_cast<double>(steps_ - plan_start_step_) * cfg_.dt_s; }
  const Profile& plan() const { return plan_; }
  bool planDone() const { return planTime() >= plan_.duration(); }
  Pose2 commandedPose() const { return cmd_pose_.pose(); }

  Pose2 pose() const { return plant_->pose(); }
  Twist twist() const { return plant_->twist(); }
  // A motor ran at its voltage or current limit in the last step: which wheel, or -1.
  int saturatedWheel() const { return saturated_wheel_; }
  double distance() const { return distance_m_; }  // [m] driven in all

  double soc() const { return battery_.soc(); }
  double voltage() const { return battery_.terminalVoltage(); }
  bool modelledBattery() const { return !cfg_.battery.model.ideal; }
  // Charging: the charger's current into the battery while on, until it is full. Only at rest.
  void setCharging(bool on) { charging_ = on; }
  bool charging() const { return charging_; }
  double chargeDrawn() const { return drawn_As_; }  // [A·s] drawn by the motors in all

 private:
  RunConfig cfg_;
  std::unique_ptr<Plant> plant_;
  LoopSetup setup_;
  LoopControl loop_;
  Battery battery_;
  double charge_current_A_;
  bool charging_ = false;
  Profile plan_;
  ProfileCursor cursor_;
  long plan_start_step_ = 0;
  PoseIntegrator cmd_pose_;
  long steps_ = 0;
  int saturated_wheel_ = -1;
  double distance_m_ = 0, drawn_As_ = 0;
};

// A stop from the command c at the limits' accelerations: v and ω each ramped to zero.
Profile brakingProfile(const Command& c, const MotionLimits& lim);

}  // namespace amr
