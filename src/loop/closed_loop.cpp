#include "loop/closed_loop.h"

#include <cmath>

#include "common/interrupt.h"
#include "config/mission_clock.h"
#include "config/run_config_check.h"
#include "loop/state_check.h"
#include "results/run_accumulator.h"

namespace amr {

BackendResult runClosedLoop(const RunConfig& cfg, Plant& plant, const LoopSetup& setup,
                            const StepObserver& observe) {
  validate(cfg);  // what every plant and the loop rely on
  const double dt = cfg.dt_s;
  RunAccumulator acc(cfg, setup.backend);
  const StateCheck check(cfg, acc.result().backend, setup.contact);
  LoopControl loop(cfg, setup);
  // The plan's heading in the floor's frame: a slope's pull in the feed-forward.
  double ref_heading = cfg.start.theta_rad;

  auto control = [&](const Command& cmd, const Command& ref) {
    loop.step(plant, acc.driver(), cmd, ref, ref_heading);
  };

  const long settle = setup.contact ? std::lround(setup.settle_s / dt) : 0;
  for (long s = 0; s < settle; ++s) {
    if ((s & 1023) == 0) throwIfInterrupted();
    control(Command{}, Command{});
  }
  plant.beginAccounting();

  MissionClock clock(cfg);
  PoseIntegrator cmd_pose(cfg.start);
  for (long s = 0; clock.begin(s, acc.batteryEmpty(), acc.soc()); ++s) {
    if ((s & 1023) == 0) throwIfInterrupted();
    const double t = static_cast<double>(s) * dt;
    const Command& cmd = clock.start();
    ref_heading = cmd_pose.pose().theta_rad;
    control(cfg.pose_tracking ? trackPose(cmd, cmd_pose.pose(), plant.pose(), cfg.tracking) : cmd,
            cmd);
    cmd_pose.step(clock.mid().v_m_s, clock.mid().w_rad_s, dt, clock.mid().vy_m_s);
    const std::array<WheelStep, kWheels>& wheels = loop.drive().wheels();
    const Pose2 pose = plant.pose();
    const Twist tw = plant.twist();
    check.step(s, t, pose, tw.v_m_s, tw.w_rad_s, wheels);
    acc.step(t, clock, cmd_pose.pose(), pose, tw.v_m_s, tw.w_rad_s, wheels);
    if (observe) {
      StepSample x{t + dt, tw, {}, {}, {}};
      for (int k = 0; k < kWheels; ++k) {
        x.wheel_speed_rad_s[k] = wheels[k].w_rad_s;
        x.motor_torque_Nm[k] = wheels[k].motor.torque_Nm / loop.drive().wheelsPerMotor();
        x.electrical_W[k] =
            wheels[k].command.V * wheels[k].motor.i_mean_A / loop.drive().wheelsPerMotor();
      }
      observe(x);
    }
  }
  plant.report(acc.result());
  return acc.finish(plant.pose(), cmd_pose.pose());
}

}  // namespace amr
