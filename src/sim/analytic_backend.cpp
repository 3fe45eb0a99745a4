#include "sim/analytic_backend.h"

#include <cmath>
#include <stdexcept>

#include "sim/run_accumulator.h"

namespace amr {

Pose2 integrateCommand(const Profile& profile, const Pose2& start, double dt) {
  ProfileCursor cursor(profile);
  Pose2 p = start;
  const long n = std::lround(profile.duration() / dt);
  for (long s = 0; s < n; ++s) {
    const Command c = cursor.at((static_cast<double>(s) + 0.5) * dt);
    integratePose(p, c.v_m_s, c.w_rad_s, dt);
  }
  return p;
}

BackendResult runAnalytic(const RunConfig& cfg) {
  const AnalyticParams& plant = cfg.analytic;
  const AnalyticParams ff = cfg.analyticAs(cfg.feedforward);
  const MotorIntegrator motor(cfg.motor, cfg.dt_s);
  RunAccumulator acc(cfg, std::string("analytic:") + variantName(plant.variant));
  std::array<WheelSpeedController, kWheels> controllers;
  std::array<double, kWheels> current{};
  std::array<WheelStep, kWheels> wheels;
  ProfileCursor cursor(cfg.profile);
  BodyVelocity body;
  Pose2 pose = cfg.start, cmd_pose = cfg.start;
  const double dt = cfg.dt_s;
  const long n = std::lround(cfg.profile.duration() / dt);
  for (long s = 0; s < n; ++s) {
    const double t = static_cast<double>(s) * dt;
    const Command cmd = cursor.at(t);
    const SideSpeeds target = wheelSpeedsFor(cmd.v_m_s, cmd.w_rad_s, plant.R_m, plant.L_m);
    const SideSpeeds actual = wheelSpeedsFor(body.v_m_s, body.w_rad_s, plant.R_m, plant.L_m);
    double tau_ff_left = 0, tau_ff_right = 0;
    if (cfg.use_feedforward) {
      const InverseResult inv = inverseDynamics(ff, cmd.v_m_s, cmd.w_rad_s, cmd.dv_m_s2, cmd.dw_rad_s2);
      tau_ff_left = 0.5 * inv.tau_left_Nm;  // two motors a side share the side torque
      tau_ff_right = 0.5 * inv.tau_right_Nm;
    }
    double tau_left = 0, tau_right = 0;
    for (int k = 0; k < kWheels; ++k) {
      const bool left = isLeft(k);
      const double w_target = left ? target.left_rad_s : target.right_rad_s;
      const double w_wheel = left ? actual.left_rad_s : actual.right_rad_s;
      WheelStep& ws = wheels[k];
      ws.w_rad_s = w_wheel;
      ws.i0_A = current[k];
      ws.command = controllers[k].update(cfg.motor, cfg.driver, cfg.gains, w_target, w_wheel,
                                         left ? tau_ff_left : tau_ff_right, dt);
      ws.motor = motor.step(current[k], ws.command.V, w_wheel);
      current[k] = ws.motor.i_end_A;
      (left ? tau_left : tau_right) += ws.motor.torque_Nm;
    }
    const BodyVelocity next = forwardStep(plant, body, tau_left, tau_right, dt);
    const double v_mid = 0.5 * (body.v_m_s + next.v_m_s), w_mid = 0.5 * (body.w_rad_s + next.w_rad_s);
    integratePose(pose, v_mid, w_mid, dt);
    const Command cmd_mid = cursor.at(t + 0.5 * dt);
    integratePose(cmd_pose, cmd_mid.v_m_s, cmd_mid.w_rad_s, dt);

    // Robot half of the ledger: where the wheel work went, at the step's mid speeds.
    EnergyLedger& L = acc.result().ledger;
    L.kinetic_energy_change_J += 0.5 * plant.massEff() * (next.v_m_s * next.v_m_s - body.v_m_s * body.v_m_s) +
                                 0.5 * plant.yawInertiaEff() * (next.w_rad_s * next.w_rad_s - body.w_rad_s * body.w_rad_s);
    L.rolling_resistance_J += plant.rollingForce() * (plant.rollingHasSign() ? std::abs(v_mid) : v_mid) * dt;
    L.sliding_friction_J += plant.slideMoment() * std::abs(w_mid) * dt;
    L.viscous_J += (plant.mu_v * v_mid * v_mid + plant.viscousRot() * w_mid * w_mid) * dt;
    body = next;
    if (!std::isfinite(body.v_m_s) || !std::isfinite(body.w_rad_s) || !std::isfinite(current[0]))
      throw std::runtime_error("analytic backend: state not finite at step " + std::to_string(s) +
                               " (t = " + std::to_string(t) + " s)");
    acc.step(t, cmd, cmd_pose, pose, body.v_m_s, body.w_rad_s, wheels);
  }
  return acc.finish(pose, cmd_pose);
}

}  // namespace amr
