#include "loop/loop_control.h"

namespace amr {

LoopControl::LoopControl(const RunConfig& cfg, const LoopSetup& setup)
    : cfg_(cfg),
      slip_targets_(setup.slip_targets),
      ff_(coefficients(setup.feedforward)),
      drive_(cfg),
      slip_solver_(setup.feedforward, kSlipRegularisation_m_s) {}

void LoopControl::step(Plant& plant, const DriverLimits& driver, const Command& cmd,
                       const Command& ref, double ref_heading) {
  SideSpeeds target;
  if (slip_targets_) {
    // The lateral velocity is the body's state from step to step (m·dv_y/dt is friction's too),
    // over the time since the last solved step.
    const SkidSolution s =
        slip_solver_.solve(cmd.v_m_s, cmd.w_rad_s, ref.dv_m_s2, ref.dw_rad_s2, ref_heading, &slip_,
                           (1 + unsolved_steps_) * cfg_.dt_s);
    const SideSpeeds rolling = wheelSpeedsFor(cmd.v_m_s, cmd.w_rad_s, ff_.R_m, ff_.L_m);
    if (s.converged) {
      slip_ = s.slip;
      solved_rolling_ = rolling;
      unsolved_steps_ = 0;
    } else {
      ++unsolved_steps_;
    }
    // An unsolved step's best iterate is no target: near a wheel's sticking point it can be any
    // speed (on tests/data/heavy_pivot_square.yaml 78 steps of 18 830 did not solve, their
    // iterates up to 1e27 rad/s, each a ±48 V kick: the ±200 N·m "limit cycle" at every turn's
    // end). It holds the last solved slip and follows the command's change since by the rolling
    // kinematics, so the target stays continuous.
    // (the change in parentheses: zero on a solved step, so the target is its slip bit for bit)
    target = {slip_.u_left_m_s / ff_.R_m + (rolling.left_rad_s - solved_rolling_.left_rad_s),
              slip_.u_right_m_s / ff_.R_m + (rolling.right_rad_s - solved_rolling_.right_rad_s)};
  } else {
    target = wheelSpeedsFor(cmd.v_m_s, cmd.w_rad_s, ff_.R_m, ff_.L_m);
  }
  InverseResult inv;
  if (cfg_.use_feedforward)
    inv = inverseDynamics(ff_, ref.v_m_s, ref.w_rad_s, ref.dv_m_s2, ref.dw_rad_s2, ref_heading);
  drive_.step(plant, driver, target, inv.tau_left_Nm, inv.tau_right_Nm);
}

}  // namespace amr
