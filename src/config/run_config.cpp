#include "config/run_config.h"

#include <cmath>

#include "model/floor_contact.h"
#include "model/robot_adjustments.h"

namespace amr {

AnalyticParams lumpedAnalytic(const TwinDescription& cfg, Variant variant) {
  AnalyticParams a;
  a.variant = variant;
  a.mu_v = cfg.viscous_N_s_per_m;
  a.g_m_s2 = cfg.world.gravity_m_s2;
  const RobotModel& r = cfg.robot;
  a.m_kg = r.mass_kg;
  a.Iz_kgm2 = r.Iz_kgm2;
  a.R_m = r.wheel_radius_m;
  a.L_m = r.track_m;
  a.a_m = r.halfWheelbase();
  a.wheel_inertia_kgm2 =
      r.wheel_spin_inertia_kgm2 + cfg.motor.rotor_inertia_kgm2 / wheelsPerMotor(cfg.drive);
  a.grade_rad = cfg.floor.grade_rad;
  a.grade_heading_rad = cfg.floor.grade_heading_rad;
  a.contact_law = cfg.physics.contact_law;
  a.longitudinal_friction_ratio = cfg.physics.longitudinal_friction_ratio;
  a.slip_velocity_m_s = cfg.floor.slip_velocity_m_s;
  // The CoM from the wheel-centre midpoint (the wheels at (±a, ±b) about it) and above the floor
  // (the wheels' centres at R).
  Eigen::Vector3d mid = Eigen::Vector3d::Zero();
  for (const WheelInfo& w : r.wheels) mid += 0.25 * w.p_B_m;
  a.com_x_m = r.com_B_m.x() - mid.x();
  a.com_y_m = r.com_B_m.y() - mid.y();
  a.com_height_m = r.com_B_m.z() - mid.z() + r.wheel_radius_m;
  // A side's wheels chained, or a motor each on one voltage: at the wheel, dτ/dω = −Kt·Ke/Ra.
  a.drive = cfg.drive;
  a.motor_damping_Nm_s = cfg.drive == DriveTopology::PerWheel
                             ? cfg.motor.Kt_Nm_per_A() * cfg.motor.Ke_V_s_per_rad / cfg.motor.Ra_ohm
                             : 0.0;
  if (cfg.drive == DriveTopology::PerWheel) {
    const double eta = cfg.motor.efficiency;
    a.motor_friction_Nm = cfg.motor.friction_torque_Nm;
    a.motor_friction_eps_rad_s = cfg.motor.friction_speed_eps_rad_s;
    a.motor_regen_torque_ratio = 1.0 / (eta * eta);
  }
  // The wheel-floor pair (model/floor_contact.h); a rolling-friction length c resists with a
  // torque c·N, a force c·N/R.
  const FloorContact pair = floorContact(r.wheel_contact, cfg.floor);
  a.mu_s = pair.friction;
  a.mu_r = pair.rolling_friction_m / r.wheel_radius_m;
  return a;
}

double plannedDuration(const RunConfig& cfg) {
  const MissionOptions& m = cfg.mission;
  if (!m.enabled) return cfg.profile.duration();
  if (m.repeat > 0) return m.repeat * (cfg.profile.duration() + m.dwell_s);
  return m.max_duration_s;
}

long plannedMissions(const RunConfig& cfg) {
  const MissionOptions& m = cfg.mission;
  if (!m.enabled) return 1;
  if (m.repeat > 0) return m.repeat;
  return static_cast<long>(std::ceil(m.max_duration_s / (cfg.profile.duration() + m.dwell_s)));
}

void addPayload(TwinDescription& d, double kg) {
  RobotAdjustments payload;
  payload.payload_kg = kg;
  d.robot = buildRobotModel(adjustedDescription(d.robot.description, payload));
}

}  // namespace amr
