#include "vehicle/vehicle_twin.h"

#include <algorithm>
#include <cmath>

#include "config/run_config_check.h"
#include "control/pose_tracker.h"
#include "loop/analytic_backend.h"
#include "loop/analytic_plant.h"
#include "physics/physics_backend.h"

namespace amr {
namespace {

RunConfig twinConfig(RunConfig cfg, TwinBackend backend) {
  cfg.log_time_series = false;
  // A vehicle localises itself: on contact physics the command is corrected from the pose error
  // (the analytic plant is model-matched and follows its command exactly open loop, as in a run).
  cfg.pose_tracking = backend == TwinBackend::Physics;
  // The analytic twin is the extended model (wheel slip, the contact law): the paper's variant
  // turns without lateral friction cost.
  cfg.variant = Variant::Extended;
  validate(cfg);
  return cfg;
}

std::unique_ptr<Plant> makePlant(const RunConfig& cfg, TwinBackend backend) {
  if (backend == TwinBackend::Physics) return makeBulletPlant(cfg);
  return std::make_unique<AnalyticPlant>(cfg);
}

}  // namespace

Profile brakingProfile(const Command& c, const MotionLimits& lim) {
  const double tv = std::abs(c.v_m_s) / lim.a_max_m_s2,
               tw = std::abs(c.w_rad_s) / lim.alpha_max_rad_s2;
  const double a = c.v_m_s > 0 ? -lim.a_max_m_s2 : lim.a_max_m_s2,
               alpha = c.w_rad_s > 0 ? -lim.alpha_max_rad_s2 : lim.alpha_max_rad_s2;
  Profile p;
  const double t1 = std::min(tv, tw);
  if (t1 > 0) p.append(t1, c.v_m_s, a, c.w_rad_s, alpha);
  if (tv > t1) p.append(tv - t1, c.v_m_s + a * t1, a, 0, 0);
  if (tw > t1) p.append(tw - t1, 0, 0, c.w_rad_s + alpha * t1, alpha);
  return p;
}

VehicleTwin::VehicleTwin(const RunConfig& cfg, TwinBackend backend, double charge_current_A)
    : cfg_(twinConfig(cfg, backend)),
      plant_(makePlant(cfg_, backend)),
      setup_(backend == TwinBackend::Physics ? physicsSetup(cfg_) : analyticSetup(cfg_)),
      loop_(cfg_, setup_),
      battery_(cfg_.battery.model, cfg_.driver.supply_V, cfg_.dt_s),
      charge_current_A_(charge_current_A),
      cursor_(plan_),
      cmd_pose_(cfg_.start) {
  const long settle = setup_.contact ? std::lround(setup_.settle_s / cfg_.dt_s) : 0;
  for (long s = 0; s < settle; ++s)
    loop_.step(*plant_, cfg_.driver, Command{}, Command{}, cfg_.start.theta_rad);
  plant_->beginAccounting();
  cmd_pose_ = PoseIntegrator(plant_->pose());
}

void VehicleTwin::follow(Profile p) {
  plan_ = std::move(p);
  cursor_ = ProfileCursor(plan_);
  plan_start_step_ = steps_;
  cmd_pose_ = PoseIntegrator(plant_->pose());
}

void VehicleTwin::brake(const MotionLimits& lim) {
  const Command now = planDone() ? Command{} : ProfileCursor(plan_).at(planTime());
  const Pose2 at = cmd_pose_.pose();  // the stop continues the commanded pose, not the robot's
  follow(brakingProfile(now, lim));
  cmd_pose_ = PoseIntegrator(at);
}

// As runClosedLoop steps (loop/closed_loop.cpp) and RunAccumulator charges the battery
// (results/run_accumulator.cpp), step for step: the driver's supply is the terminal voltage the
// last step left, the command is sampled at the step's start, the commanded pose integrated at its
// middle, the bus power V·i of each motor drawn from the battery (regeneration burnt when the
// battery refuses it).
void VehicleTwin::step() {
  const double dt = cfg_.dt_s, tau = planTime();
  const Command cmd = cursor_.at(tau), mid = cursor_.at(tau + 0.5 * dt);
  DriverLimits driver = cfg_.driver;
  if (modelledBattery()) driver.supply_V = battery_.terminalVoltage();
  const double ref_heading = cmd_pose_.pose().theta_rad;
  loop_.step(
      *plant_, driver,
      cfg_.pose_tracking ? trackPose(cmd, cmd_pose_.pose(), plant_->pose(), cfg_.tracking) : cmd,
      cmd, ref_heading);
  cmd_pose_.step(mid.v_m_s, mid.w_rad_s, dt);
  double bus_W = 0;
  saturated_wheel_ = -1;
  const auto& wheels = loop_.drive().wheels();
  for (int k = 0; k < kWheels; ++k) {
    if (!carriesMotor(cfg_.drive, k)) continue;
    bus_W += wheels[k].command.V * wheels[k].motor.i_mean_A;
    if (wheels[k].command.voltage_saturated || wheels[k].command.current_limited)
      saturated_wheel_ = k;
  }
  const bool refused = !cfg_.battery.accepts_regeneration && bus_W < 0;
  const double P = (refused ? 0.0 : bus_W) + cfg_.mission.standby_W;
  if (charging_ && battery_.soc() >= 1.0) charging_ = false;  // full: the charger stops
  // Charging: the charger's current in, less what the drive and the electronics draw meanwhile.
  const BatteryStep b =
      charging_ && modelledBattery()
          ? battery_.stepCurrent(P / battery_.terminalVoltage() - charge_current_A_)
          : battery_.step(P);
  drawn_As_ += std::max(b.I_A, 0.0) * dt;
  distance_m_ += std::abs(plant_->twist().v_m_s) * dt;
  ++steps_;
}

}  // namespace amr
