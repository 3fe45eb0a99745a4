#include "loop/analytic_plant.h"

#include <Eigen/Geometry>
#include <cmath>

namespace amr {
namespace {
// [m/s] A lateral velocity below this has died out (1 µm over a 1000 s run): the step then skips
// the solve while nothing asks for a slide (see at_rest_sideways).
constexpr double kSlideDiedOut_m_s = 1e-9;
// The base link's CoM in the base link's frame [m]. A RobotModel not built from a description
// has no base link; the default one (a RunConfig's before it is resolved) is refused by validate
// (config/run_config_check.h) when the loop starts, and zero stands in until then.
Eigen::Vector3d baseCom_m(const RobotDescription& d) {
  const LinkDesc* base = d.link(d.root_link);
  return base ? base->inertial_origin.p : Eigen::Vector3d::Zero();
}
}  // namespace

AnalyticPlant::AnalyticPlant(const RunConfig& cfg)
    : p_(lumpedAnalytic(cfg, cfg.variant)),
      c_(coefficients(p_)),
      stepper_(c_, cfg.dt_s),
      slides_(p_.variant == Variant::Extended && p_.contact_law != ContactLaw::Pyramid),
      slide_solver_(p_, kSlipRegularisation_m_s),
      symmetric_(p_.com_y_m == 0 && p_.grade_rad == 0),
      centred_(p_.com_x_m == 0),
      dt_(cfg.dt_s),
      pose_(cfg.start),
      origin_height_m_(cfg.robot.wheel_radius_m - cfg.robot.wheels[0].p_B_m.z()),
      base_com_B_m_(baseCom_m(cfg.robot.description)),
      fixed_turn_(turnFigures(c_, 0.0)),
      on_midline_(!c_.turn.varies && fixed_turn_.icr_x_m == 0 && fixed_turn_.spread_left_m == 0 &&
                  fixed_turn_.spread_right_m == 0) {}

void AnalyticPlant::step(const std::array<double, kWheels>& tau) {
  const double heading = pose_.pose().theta_rad;
  const BodyVelocity next = stepper_.step(body_, tau[kFrontLeft] + tau[kRearLeft],
                                          tau[kFrontRight] + tau[kRearRight], heading);
  const double v_mid = 0.5 * (body_.v_m_s + next.v_m_s),
               w_mid = 0.5 * (body_.w_rad_s + next.w_rad_s);
  const TurnFigures turn = c_.turn.varies ? turnFigures(c_, w_mid) : fixed_turn_;
  const bool at_rest_sideways = lateral_m_s_ == 0 && symmetric_ &&
                                ((next.w_rad_s == 0 && body_.w_rad_s == 0) ||
                                 (centred_ && next.v_m_s == 0 && body_.v_m_s == 0));
  if (slides_ && !at_rest_sideways) {
    const double inv_dt = 1.0 / dt_;
    slip_ = slide_solver_
                .solve(next.v_m_s, next.w_rad_s, (next.v_m_s - body_.v_m_s) * inv_dt,
                       (next.w_rad_s - body_.w_rad_s) * inv_dt, heading, &slip_, dt_)
                .slip;
    pose_.step(v_mid, w_mid, dt_, 0.5 * (lateral_m_s_ + slip_.v_lateral_m_s));
    if (std::abs(slip_.v_lateral_m_s) < kSlideDiedOut_m_s) slip_.v_lateral_m_s = 0;
    lateral_m_s_ = slip_.v_lateral_m_s;
  } else {
    pose_.step(v_mid, w_mid, dt_);
  }

  // Where the wheel work went, at the step's mid speeds.
  EnergyLedger& L = ledger_;
  L.kinetic_energy_change_J +=
      0.5 * c_.m_eff_kg * (next.v_m_s * next.v_m_s - body_.v_m_s * body_.v_m_s) +
      0.5 * c_.Iz_eff_kgm2 * (next.w_rad_s * next.w_rad_s - body_.w_rad_s * body_.w_rad_s);
  const RollingLoad roll = rollingLoad(c_, v_mid, w_mid, kRollingSignEps_m_s);
  L.rolling_resistance_J += (roll.F_N * v_mid + roll.M_Nm * w_mid) * dt_;
  L.sliding_friction_J += turn.M_friction_Nm * std::abs(w_mid) * dt_;
  L.viscous_J += (c_.c_lin_N_s_per_m * v_mid * v_mid + c_.c_rot_Nm_s * w_mid * w_mid) * dt_;
  L.potential_energy_change_J += gradeForce(c_, heading) * v_mid * dt_;  // m·g·Δh on a slope
  body_ = next;
  if (on_midline_) {  // the pivot at the origin, a side's wheels at one speed
    const SideSpeeds w = wheelSpeedsFor(body_.v_m_s, body_.w_rad_s, c_.R_m, c_.L_m);
    wheel_rad_s_ = {w.left_rad_s, w.left_rad_s, w.right_rad_s, w.right_rad_s};
    return;
  }
  const TurnFigures now = c_.turn.varies ? turnFigures(c_, body_.w_rad_s) : turn;
  const SideSpeeds w = wheelSpeedsFor(body_.v_m_s, body_.w_rad_s, c_.R_m, now.L_m);
  // A motor a wheel with unequal loads: the side's front and rear wheels apart by the spread.
  const double half_l = 0.5 * now.spread_left_m * body_.w_rad_s / c_.R_m,
               half_r = 0.5 * now.spread_right_m * body_.w_rad_s / c_.R_m;
  wheel_rad_s_ = {w.left_rad_s + half_l, w.left_rad_s - half_l, w.right_rad_s + half_r,
                  w.right_rad_s - half_r};
}

BodyState AnalyticPlant::body() const {
  const Pose2 p = pose_.pose();
  BodyState b;
  b.R_FB = Eigen::AngleAxisd(p.theta_rad, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  const Eigen::Vector3d r = b.R_FB * base_com_B_m_;  // origin to CoM
  b.com_m = Eigen::Vector3d(p.x_m, p.y_m, origin_height_m_) + r;
  b.v_m_s = b.R_FB * Eigen::Vector3d(body_.v_m_s, lateral_m_s_, 0) +
            Eigen::Vector3d(0, 0, body_.w_rad_s).cross(r);
  return b;
}

void AnalyticPlant::report(BackendResult& r) const {
  EnergyLedger& L = r.ledger;
  L.kinetic_energy_change_J = ledger_.kinetic_energy_change_J;
  L.rolling_resistance_J = ledger_.rolling_resistance_J;
  L.sliding_friction_J = ledger_.sliding_friction_J;
  L.viscous_J = ledger_.viscous_J;
  L.potential_energy_change_J = ledger_.potential_energy_change_J;
}

}  // namespace amr
