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
    // The lateral velocity is the body's state from step to step (m·dv_y/dt is friction's too).
    slip_ = slip_solver_
                .solve(cmd.v_m_s, cmd.w_rad_s, ref.dv_m_s2, ref.dw_rad_s2, ref_heading, &slip_,
                       cfg_.dt_s)
                .slip;
    target = {slip_.u_left_m_s / ff_.R_m, slip_.u_right_m_s / ff_.R_m};
  } else {
    target = wheelSpeedsFor(cmd.v_m_s, cmd.w_rad_s, ff_.R_m, ff_.L_m);
  }
  InverseResult inv;
  if (cfg_.use_feedforward)
    inv = inverseDynamics(ff_, ref.v_m_s, ref.w_rad_s, ref.dv_m_s2, ref.dw_rad_s2, ref_heading);
  drive_.step(plant, driver, target, inv.tau_left_Nm, inv.tau_right_Nm);
}

}  // namespace amr
