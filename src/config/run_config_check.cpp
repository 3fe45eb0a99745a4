#include "config/run_config_check.h"

#include <cmath>
#include <string>

#include "common/input_error.h"

namespace amr {

namespace {

class Checker {
 public:
  explicit Checker(const RunConfig& cfg) : run_(cfg.name) {}

  void positive(const char* field, double x) const {
    if (!(std::isfinite(x) && x > 0)) fail(field, x, "a finite value > 0");
  }
  void nonNegative(const char* field, double x) const {
    if (!(std::isfinite(x) && x >= 0)) fail(field, x, "a finite value >= 0");
  }
  void finite(const char* field, double x) const {
    if (!std::isfinite(x)) fail(field, x, "a finite value");
  }
  void fraction(const char* field, double x, bool zero_allowed = true) const {
    if (!(x >= 0 && x <= 1 && (zero_allowed || x > 0)))
      fail(field, x, zero_allowed ? "a fraction in [0, 1]" : "a fraction in (0, 1]");
  }
  [[noreturn]] void fail(const std::string& field, double x, const std::string& expected) const {
    throw InvalidRunConfig("run '" + run_ + "': " + field + " = " + showNumber(x) + ": expected " +
                           expected);
  }

 private:
  std::string run_;
};

}  // namespace

void validate(const RunConfig& cfg) {
  const Checker c(cfg);
  c.positive("dt_s", cfg.dt_s);
  c.positive("log_interval_s", cfg.log_interval_s);  // below dt_s: every step is logged
  if (cfg.profile.pieces().empty() || !(cfg.profile.duration() > 0))
    c.fail("profile duration_s", cfg.profile.duration(), "a profile of positive duration");
  if (cfg.max_kept_log_rows <= 0)
    c.fail("max_kept_log_rows", static_cast<double>(cfg.max_kept_log_rows), "at least 1");
  c.finite("start.x_m", cfg.start.x_m);
  c.finite("start.y_m", cfg.start.y_m);
  c.finite("start.theta_rad", cfg.start.theta_rad);

  // The robot as the analytic model lumps it, each figure named by its source.
  const AnalyticParams a = lumpedAnalytic(cfg, cfg.variant);
  c.positive("robot.mass_kg", a.m_kg);
  c.positive("robot.Iz_kgm2", a.Iz_kgm2);
  c.positive("robot.wheel_radius_m", a.R_m);
  c.positive("robot.track_m", a.L_m);
  c.nonNegative("robot half wheelbase", a.a_m);
  c.nonNegative("robot wheel and rotor inertia", a.wheel_inertia_kgm2);
  c.nonNegative("wheel-floor friction", a.mu_s);
  c.nonNegative("wheel-floor rolling friction", a.mu_r);
  c.nonNegative("robot.viscous_N_s_per_m", a.mu_v);
  c.positive("world.gravity_m_s2", a.g_m_s2);
  c.positive("physics.longitudinal_friction_ratio", a.longitudinal_friction_ratio);
  c.finite("floor.grade_rad", a.grade_rad);
  c.finite("floor.grade_heading_rad", a.grade_heading_rad);

  const MotorParams& m = cfg.motor;
  c.positive("motor.Ra_ohm", m.Ra_ohm);
  c.nonNegative("motor.La_H", m.La_H);
  c.positive("motor.Ke_V_s_per_rad", m.Ke_V_s_per_rad);
  c.fraction("motor.efficiency", m.efficiency, false);
  c.nonNegative("motor.friction_torque_Nm", m.friction_torque_Nm);
  c.nonNegative("motor.rotor_inertia_kgm2", m.rotor_inertia_kgm2);
  c.positive("motor.friction_speed_eps_rad_s", m.friction_speed_eps_rad_s);
  c.positive("driver.supply_V", cfg.driver.supply_V);
  c.positive("driver.current_limit_A", cfg.driver.current_limit_A);
  c.nonNegative("gains.Kp_V_per_rad_s", cfg.gains.Kp_V_per_rad_s);
  c.nonNegative("gains.Ki_V_per_rad", cfg.gains.Ki_V_per_rad);
  c.positive("paper_torque_constant_Nm_per_A", cfg.paper_torque_constant_Nm_per_A);
  const PoseTrackingGains& t = cfg.tracking;
  c.nonNegative("tracking.k_x_per_s", t.k_x_per_s);
  c.nonNegative("tracking.k_y_per_m2", t.k_y_per_m2);
  c.nonNegative("tracking.k_theta_per_m", t.k_theta_per_m);
  c.nonNegative("tracking.deadband_m", t.deadband_m);
  c.nonNegative("tracking.deadband_rad", t.deadband_rad);

  const PhysicsSettings& p = cfg.physics;
  c.positive("physics.contact_stiffness_N_per_m", p.contact_stiffness_N_per_m);
  c.positive("physics.contact_damping_N_s_per_m", p.contact_damping_N_s_per_m);
  if (p.solver_iterations < 1)
    c.fail("physics.solver_iterations", p.solver_iterations, "at least 1");
  c.nonNegative("physics.solver_residual_m2_s2", p.solver_residual_m2_s2);
  c.nonNegative("physics.settle_s", p.settle_s);
  c.nonNegative("floor.lateral_friction", cfg.floor.lateral_friction);
  c.nonNegative("floor.rolling_friction_m", cfg.floor.rolling_friction_m);
  c.nonNegative("floor.slip_velocity_m_s", cfg.floor.slip_velocity_m_s);
  if (cfg.floor.slip_velocity_m_s > 0 && p.contact_law == ContactLaw::Pyramid)
    c.fail("floor.slip_velocity_m_s", cfg.floor.slip_velocity_m_s,
           "0 with physics.contact_law pyramid (the slip law is the circle's or the ellipse's)");

  const BatteryParams& b = cfg.battery.model;
  if (!b.ideal) {
    c.positive("battery.capacity_Ah", b.capacity_Ah);
    c.positive("battery.rated_current_A", b.rated_current_A);
    c.nonNegative("battery.R0_ohm", b.R0_ohm);
    c.nonNegative("battery.cutoff_V", b.cutoff_V);
    c.nonNegative("battery.cutoff_delay_s", b.cutoff_delay_s);
    c.positive("battery.peukert_exponent", b.peukert_exponent);
    c.fraction("battery.initial_soc", b.initial_soc);
    c.fraction("battery.charge_efficiency", b.charge_efficiency, false);
    if (b.ocv_soc.size() < 2 || b.ocv_soc.size() != b.ocv_V.size())
      c.fail("battery.ocv rows", static_cast<double>(b.ocv_soc.size()),
             "at least two [soc, V] rows, as many voltages");
  }
  const MissionOptions& mo = cfg.mission;
  if (mo.enabled) {
    if (mo.repeat < 0) c.fail("mission.repeat", mo.repeat, "a count >= 0 (0: until empty)");
    c.fraction("mission.until_soc", mo.until_soc);
    c.nonNegative("mission.dwell_s", mo.dwell_s);
    c.nonNegative("mission.standby_W", mo.standby_W);
    c.positive("mission.max_duration_s", mo.max_duration_s);
  }
}

}  // namespace amr
