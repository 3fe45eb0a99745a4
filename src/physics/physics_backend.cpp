#include "physics/physics_backend.h"

#include <cmath>

#include "common/interrupt.h"
#include "physics/bullet_robot.h"
#include "sim/run_accumulator.h"
#include "sim/run_config_check.h"
#include "sim/state_check.h"

namespace amr {

BackendResult runPhysics(const RunConfig& cfg, const PhysicsObserver& observe) {
  validate(cfg);
  const double dt = cfg.dt_s;
  const AnalyticParams ff_params = cfg.analyticAs(cfg.feedforward);
  const AnalyticCoeffs ff = coefficients(ff_params);
  const double R = cfg.analytic.R_m;
  // Viscous drag μv as bearing drag at each wheel, c·(R·ω) per unit rim speed with c = μv/4:
  // μv·v on a straight line and μv·b_eff²·ω in a turn, the extended variant's terms.
  const double c_bearing_Nm_s = 0.25 * cfg.analytic.mu_v * R * R;
  const MotorIntegrator motor(cfg.motor, dt);
  BulletRobot robot(cfg.robot, cfg.floor, cfg.physics, cfg.analytic.g_m_s2, dt, cfg.start,
                    cfg.motor.rotor_inertia_kgm2);
  RunAccumulator acc(cfg, cfg.pose_tracking ? "physics:tracked" : "physics");
  const StateCheck check(cfg, acc.result().backend, true);
  // One speed controller a side, measuring the side's mean wheel speed and commanding both its
  // motors, as the analytic plant's sides are driven. Four integrators, one a wheel, wind up
  // against each other on Coulomb contact: in a corner the front and rear wheels of a side carry
  // different traction, and on the straight after it both wheels stick to the floor at the same
  // speed, so no speed error ever unwinds them (measured on the rounded square: ±0.15-0.2 N·m
  // held front against rear on every straight, +33 % charge on the straights).
  std::array<WheelSpeedController, 2> controllers;  // left, right
  std::array<double, kWheels> current{};
  std::array<WheelStep, kWheels> wheels;
  std::array<double, kWheels> joint_torque{};

  // One control step: wheel controllers → motors → joint torques → Bullet. The wheel-speed
  // targets follow `cmd` (tracking-corrected or not); the feed-forward follows the plan `ref`:
  // its Coulomb terms switch with sgn(ω), and a tracker's small ω corrections would toggle the
  // whole sliding moment (±0.42 N·m a motor here), doubling the charge with no gain in tracking.
  // Wheel-speed targets from the feed-forward model's kinematics: the paper's unicycle (4)-(5),
  // or the extended model's side speeds, which carry the slip that the contact law, the yaw
  // accelerations and the centripetal load ask of the friction (sideSlip, dynamics.h; warm-started
  // step to step).
  SideSlip slip;
  double ref_heading =
      cfg.start.theta_rad;  // the plan's heading in the floor's frame (a slope's pull)
  auto control = [&](const Command& cmd, const Command& ref) {
    SideSpeeds target;
    if (cfg.feedforward == Variant::Extended) {
      slip = sideSlip(ff_params, cmd.v_m_s, cmd.w_rad_s, ref.dv_m_s2, ref.dw_rad_s2, slip,
                      ref_heading);
      target = {slip.u_left_m_s / R, slip.u_right_m_s / R};
    } else {
      target = wheelSpeedsFor(cmd.v_m_s, cmd.w_rad_s, R, ff.L_m);
    }
    InverseResult inv;
    if (cfg.use_feedforward)
      inv = inverseDynamics(ff, ref.v_m_s, ref.w_rad_s, ref.dv_m_s2, ref.dw_rad_s2, ref_heading);
    VoltageCommand side_command[2];
    for (int side = 0; side < 2; ++side) {
      const int front = side == 0 ? kFrontLeft : kFrontRight,
                rear = side == 0 ? kRearLeft : kRearRight;
      const double w_side = 0.5 * (robot.wheelSpeed(front) + robot.wheelSpeed(rear));
      side_command[side] = controllers[side].update(
          motor, acc.driver(), cfg.gains, side == 0 ? target.left_rad_s : target.right_rad_s,
          w_side, 0.5 * (side == 0 ? inv.tau_left_Nm : inv.tau_right_Nm), dt);
    }
    for (int k = 0; k < kWheels; ++k) {
      const double w = robot.wheelSpeed(k);
      WheelStep& ws = wheels[k];
      ws.w_rad_s = w;
      ws.i0_A = current[k];
      ws.command = side_command[isLeft(k) ? 0 : 1];
      ws.motor = motor.step(current[k], ws.command.V, w);
      current[k] = ws.motor.i_end_A;
      joint_torque[k] = ws.motor.torque_Nm - c_bearing_Nm_s * w;
    }
    robot.step(joint_torque);
  };

  // Let the soft contacts settle under the motors holding still; not part of the run.
  const long settle = std::lround(cfg.physics.settle_s / dt);
  for (long s = 0; s < settle; ++s) {
    throwIfInterrupted();
    control(Command{}, Command{});
  }
  const double E_kin0 = robot.kineticEnergy(), E_pot0 = robot.potentialEnergy();

  EnergyLedger& Lg = acc.result().ledger;
  std::array<double, kWheels> sum_N{}, sum_slip_long2{}, sum_slip_lat2{};
  MissionClock clock(cfg);
  PoseIntegrator cmd_pose(cfg.start);
  long n = 0;
  for (long s = 0; clock.begin(s, acc.batteryEmpty(), acc.soc()); n = ++s) {
    throwIfInterrupted();
    const double t = static_cast<double>(s) * dt;
    const Command& cmd = clock.start();
    ref_heading = cmd_pose.pose().theta_rad;
    control(cfg.pose_tracking ? trackPose(cmd, cmd_pose.pose(), robot.pose(), cfg.tracking) : cmd,
            cmd);
    for (int k = 0; k < kWheels; ++k)
      Lg.viscous_J += c_bearing_Nm_s * wheels[k].w_rad_s * wheels[k].w_rad_s * dt;

    // Contact work from the solver's impulses and the post-step velocities it solved for.
    for (const WheelContactRecord& c : robot.contacts()) {
      const btVector3 v = robot.wheelPointVelocity(c.wheel, c.lever_arm);
      const double slip_long = v.dot(c.dir_rolling), slip_lat = v.dot(c.dir_axle);
      Lg.sliding_friction_J -= c.rolling_impulse_N_s * slip_long + c.lateral_impulse_N_s * slip_lat;
      Lg.rolling_resistance_J -=
          c.rolling_friction_impulse_Nm_s * robot.wheelAngularVelocity(c.wheel).dot(c.dir_axle);
      Lg.contact_normal_J -= c.normal_impulse_N_s * v.dot(c.normal_on_wheel);
      sum_N[c.wheel] += c.normal_impulse_N_s / dt;
      sum_slip_long2[c.wheel] += slip_long * slip_long;
      sum_slip_lat2[c.wheel] += slip_lat * slip_lat;
    }
    cmd_pose.step(clock.mid().v_m_s, clock.mid().w_rad_s, dt);
    const Pose2 pose = robot.pose();
    const double v = robot.forwardSpeed(), w = robot.yawRate();
    check.step(s, t, pose, v, w, wheels);
    acc.step(t, clock, cmd_pose.pose(), pose, v, w, wheels);
    if (observe) {
      PhysicsSample x{t + dt, v, robot.lateralSpeed(), w, {}, {}, {}};
      for (int k = 0; k < kWheels; ++k) {
        x.wheel_speed_rad_s[k] = wheels[k].w_rad_s;
        x.motor_torque_Nm[k] = wheels[k].motor.torque_Nm;
        x.electrical_W[k] = wheels[k].command.V * wheels[k].motor.i_mean_A;
      }
      observe(x);
    }
  }
  Lg.kinetic_energy_change_J = robot.kineticEnergy() - E_kin0;
  Lg.potential_energy_change_J = robot.potentialEnergy() - E_pot0;
  BackendResult r = acc.finish(robot.pose(), cmd_pose.pose());
  r.has_contact_stats = true;
  for (int k = 0; k < kWheels; ++k) {
    const double steps = static_cast<double>(std::max(n, 1L));
    r.wheel_contact[k] = {sum_N[k] / steps, std::sqrt(sum_slip_long2[k] / steps),
                          std::sqrt(sum_slip_lat2[k] / steps)};
  }
  return r;
}

}  // namespace amr
