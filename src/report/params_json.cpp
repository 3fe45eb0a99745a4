#include <cmath>
#include <filesystem>

#include "report/summary_json.h"

namespace amr {
namespace {
nlohmann::json q(double value, const char* unit, const char* what) {
  return {{"value", value}, {"unit", unit}, {"what", what}};
}
}  // namespace

std::string shownPath(const std::string& path, const std::string& from) {
  if (from.empty() || path.rfind(kEmbeddedPrefix, 0) == 0) return path;
  return std::filesystem::absolute(path)
      .lexically_normal()
      .lexically_relative(from)
      .generic_string();
}

nlohmann::json paramsJson(const Scenario& sc, const std::string& paths_from) {
  const RunConfig& r = sc.run;
  const AnalyticParams a = lumpedAnalytic(r, r.variant);
  const MotorParams& m = r.motor;
  nlohmann::json j;
  if (!paths_from.empty()) j["paths_relative_to"] = "the output folder (--out)";
  j["scenario"] = shownPath(sc.source, paths_from);
  j["urdf"] = shownPath(sc.urdf_path, paths_from);
  j["motor_datasheet"] = shownPath(sc.motor_path, paths_from);
  j["robot"] = {
      {"m", q(a.m_kg, "kg", "total mass (all URDF links)")},
      {"Iz", q(a.Iz_kgm2, "kg*m^2",
               "yaw inertia about the CoM (parallel-axis sum of the URDF inertials)")},
      {"R", q(a.R_m, "m", "wheel radius")},
      {"L", q(a.L_m, "m", "left-right wheel distance (track), eqs (5),(7); = 2b")},
      {"a", q(a.a_m, "m", "half-wheelbase (front-rear axle distance / 2), extended variant")},
      {"J_wheel",
       q(r.robot.wheel_spin_inertia_kgm2, "kg*m^2", "wheel spin inertia about its axle")},
      {"J_rotor_out",
       q(m.rotor_inertia_kgm2, "kg*m^2", "motor rotor inertia reflected to the wheel (assumed)")},
      {"mu_r", q(a.mu_r, "-", "rolling resistance coefficient, eq (8)")},
      {"mu_s", q(a.mu_s, "-", "lateral sliding friction coefficient, eq (9)")},
      {"mu_v", q(a.mu_v, "N*s/m",
                 "viscous coefficient, eq (10); the paper reuses it in N*m*s/rad in eq (11)")},
      {"g", q(a.g_m_s2, "m/s^2", "gravity")},
  };
  j["motor"] = {
      {"name", sc.datasheet.name},
      {"Ra", q(m.Ra_ohm, "ohm", "armature resistance, eq (13)")},
      {"La", q(m.La_H, "H", "armature inductance, eq (13) (assumed)")},
      {"Ke", q(m.Ke_V_s_per_rad, "V*s/rad", "back-EMF constant at the output shaft, eq (13)")},
      {"Kt", q(m.Kt_Nm_per_A(), "N*m/A", "torque constant at the output shaft, eq (12) = eta*Ke")},
      {"eta", q(m.efficiency, "-", "gearbox efficiency Kt/Ke")},
      {"tau_f", q(m.friction_torque_Nm, "N*m", "no-load friction torque at the output shaft")},
      {"Kt_paper", q(r.paper_torque_constant_Nm_per_A, "N*m/A",
                     "torque constant the paper divides integrated torque by")},
  };
  j["driver"] = {
      {"V_supply", q(r.driver.supply_V, "V", "supply voltage bound")},
      {"I_limit", q(r.driver.current_limit_A, "A", "driver current limit (1e300 = none)")}};
  j["floor"] = {{"lateral_friction", r.floor.lateral_friction},
                {"rolling_friction_m", r.floor.rolling_friction_m}};
  j["limits"] = {{"v_max", q(sc.limits.v_max_m_s, "m/s", "")},
                 {"a_max", q(sc.limits.a_max_m_s2, "m/s^2", "")},
                 {"w_max", q(sc.limits.w_max_rad_s, "rad/s", "")},
                 {"alpha_max", q(sc.limits.alpha_max_rad_s2, "rad/s^2", "")}};
  j["route"] = {{"strategy", strategyName(sc.route.strategy)},
                {"corner_radius_m", sc.route.corner_radius_m}};
  for (const auto& w : sc.route.waypoints_m) j["route"]["waypoints_m"].push_back({w.x(), w.y()});
  // A route from a file (VDA 5050 order, waypoint CSV): the file, its own limits, what it ignored.
  if (!sc.route.source_file.empty()) j["route"]["file"] = sc.route.source_file;
  for (const auto& l : sc.route.legs)
    j["route"]["leg_v_max_m_s"].push_back(std::isinf(l.v_max_m_s) ? nlohmann::json()
                                                                  : nlohmann::json(l.v_max_m_s));
  for (const auto& h : sc.route.headings)
    j["route"]["waypoint_heading_rad"].push_back(h ? nlohmann::json(h->theta_rad)
                                                   : nlohmann::json());
  j["route"]["notes"] = sc.route.notes;
  j["controller"] = {{"Kp_V_per_rad_s", r.gains.Kp_V_per_rad_s},
                     {"Ki_V_per_rad", r.gains.Ki_V_per_rad},
                     {"feedforward", r.use_feedforward ? variantName(r.feedforward) : "none"}};
  j["battery"] = {{"accepts_regeneration", r.battery.accepts_regeneration}};
  j["sim"] = {{"dt_s", r.dt_s}, {"log_interval_s", r.log_interval_s}};
  return j;
}

}  // namespace amr
