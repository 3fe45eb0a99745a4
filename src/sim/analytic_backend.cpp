#include "sim/analytic_backend.h"

#include <cmath>
#include <limits>

#include "common/interrupt.h"
#include "sim/run_accumulator.h"
#include "sim/run_config_check.h"
#include "sim/state_check.h"

namespace amr {

std::vector<Pose2> commandedPath(const Profile& profile, const Pose2& start, double dt,
                                 long every) {
  ProfileCursor cursor(profile);
  PoseIntegrator p(start);
  std::vector<Pose2> out{start};
  const long n = std::lround(profile.duration() / dt);
  for (long s = 0; s < n; ++s) {
    const Command c = cursor.at((static_cast<double>(s) + 0.5) * dt);
    p.step(c.v_m_s, c.w_rad_s, dt);
    if ((s + 1) % every == 0 || s + 1 == n) out.push_back(p.pose());
  }
  return out;
}

Pose2 integrateCommand(const Profile& profile, const Pose2& start, double dt) {
  return commandedPath(profile, start, dt, std::numeric_limits<long>::max()).back();
}

BackendResult runAnalytic(const RunConfig& cfg) {
  validate(cfg);
  const AnalyticCoeffs plant = coefficients(cfg.analytic);
  // Model-matched feed-forward: each variant's controller inverts that variant (16)-(21).
  const AnalyticCoeffs& ff = plant;
  const MotorIntegrator motor(cfg.motor, cfg.dt_s);
  const ForwardStepper plant_step(plant, cfg.dt_s);
  RunAccumulator acc(cfg, std::string("analytic:") + variantName(cfg.analytic.variant));
  const StateCheck check(cfg, acc.result().backend, false);
  // The plant ties a side's front and rear wheels to one speed, so their controllers and motors
  // see identical inputs and hold identical states: each side is computed once, for both wheels.
  constexpr int kSideWheel[2] = {kFrontLeft, kFrontRight};
  std::array<WheelSpeedController, 2> controllers;
  std::array<double, 2> current{};
  std::array<WheelStep, kWheels> wheels;
  MissionClock clock(cfg);
  BodyVelocity body;
  PoseIntegrator pose(cfg.start), cmd_pose(cfg.start);
  EnergyLedger& L = acc.result().ledger;
  const double dt = cfg.dt_s;
  for (long s = 0; clock.begin(s, acc.batteryEmpty(), acc.soc()); ++s) {
    if ((s & 1023) == 0) throwIfInterrupted();
    const double t = static_cast<double>(s) * dt;
    const Command& cmd = clock.start();
    const DriverLimits driver = acc.driver();
    const SideSpeeds target = wheelSpeedsFor(cmd.v_m_s, cmd.w_rad_s, plant.R_m, plant.L_m);
    const SideSpeeds actual = wheelSpeedsFor(body.v_m_s, body.w_rad_s, plant.R_m, plant.L_m);
    double tau_ff[2] = {0, 0};
    if (cfg.use_feedforward) {
      const InverseResult inv = inverseDynamics(ff, cmd.v_m_s, cmd.w_rad_s, cmd.dv_m_s2,
                                                cmd.dw_rad_s2, cmd_pose.pose().theta_rad);
      tau_ff[0] = 0.5 * inv.tau_left_Nm;  // two motors a side share the side torque
      tau_ff[1] = 0.5 * inv.tau_right_Nm;
    }
    double side_torque[2];
    for (int side = 0; side < 2; ++side) {
      const double w_target = side == 0 ? target.left_rad_s : target.right_rad_s;
      const double w_wheel = side == 0 ? actual.left_rad_s : actual.right_rad_s;
      WheelStep& ws = wheels[kSideWheel[side]];
      ws.w_rad_s = w_wheel;
      ws.i0_A = current[side];
      ws.command =
          controllers[side].update(motor, driver, cfg.gains, w_target, w_wheel, tau_ff[side], dt);
      ws.motor = motor.step(current[side], ws.command.V, w_wheel);
      current[side] = ws.motor.i_end_A;
      side_torque[side] = 2.0 * ws.motor.torque_Nm;
    }
    wheels[kRearLeft] = wheels[kFrontLeft];
    wheels[kRearRight] = wheels[kFrontRight];
    const double heading = pose.pose().theta_rad;
    const BodyVelocity next = plant_step.step(body, side_torque[0], side_torque[1], heading);
    const double v_mid = 0.5 * (body.v_m_s + next.v_m_s),
                 w_mid = 0.5 * (body.w_rad_s + next.w_rad_s);
    pose.step(v_mid, w_mid, dt);
    cmd_pose.step(clock.mid().v_m_s, clock.mid().w_rad_s, dt);

    // Robot half of the ledger: where the wheel work went, at the step's mid speeds.
    L.kinetic_energy_change_J +=
        0.5 * plant.m_eff_kg * (next.v_m_s * next.v_m_s - body.v_m_s * body.v_m_s) +
        0.5 * plant.Iz_eff_kgm2 * (next.w_rad_s * next.w_rad_s - body.w_rad_s * body.w_rad_s);
    const RollingLoad roll = rollingLoad(plant, v_mid, w_mid, kRollingSignEps_m_s);
    L.rolling_resistance_J += (roll.F_N * v_mid + roll.M_Nm * w_mid) * dt;
    L.sliding_friction_J += plant.M_slide_Nm * std::abs(w_mid) * dt;
    L.viscous_J += (plant.c_lin_N_s_per_m * v_mid * v_mid + plant.c_rot_Nm_s * w_mid * w_mid) * dt;
    L.potential_energy_change_J += gradeForce(plant, heading) * v_mid * dt;  // m·g·Δh on a slope
    body = next;
    check.step(s, t, pose.pose(), body.v_m_s, body.w_rad_s, wheels);
    acc.step(t, clock, cmd_pose.pose(), pose.pose(), body.v_m_s, body.w_rad_s, wheels);
  }
  return acc.finish(pose.pose(), cmd_pose.pose());
}

}  // namespace amr
