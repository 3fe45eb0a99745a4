#include "report/summary_json.h"

#include <algorithm>
#include <cmath>

#include "loop/state_check.h"
#include "sizing/motor_sizing.h"

namespace amr {

nlohmann::json ledgerJson(const EnergyLedger& L) {
  return {{"electrical_input_J", L.electrical_input_J},
          {"copper_loss_J", L.copper_loss_J},
          {"magnetic_energy_change_J", L.magnetic_energy_change_J},
          {"gear_friction_loss_J", L.gear_friction_loss_J},
          {"wheel_work_J", L.wheel_work_J},
          {"kinetic_energy_change_J", L.kinetic_energy_change_J},
          {"rolling_resistance_J", L.rolling_resistance_J},
          {"sliding_friction_J", L.sliding_friction_J},
          {"viscous_J", L.viscous_J},
          {"potential_energy_change_J", L.potential_energy_change_J},
          {"contact_normal_J", L.contact_normal_J},
          {"battery_drawn_J", L.battery_drawn_J},
          {"regenerated_J", L.regenerated_J},
          {"residual_J", L.residual_J()},
          {"residual_fraction", L.residualFraction()},
          {"residual_within_bound", ledgerResidualWithinBound(L)}};
}

// The battery and the mission as resolved (pack figures, SI).
nlohmann::json batteryParamsJson(const RunConfig& cfg) {
  const BatteryParams& b = cfg.battery.model;
  const MissionOptions& m = cfg.mission;
  nlohmann::json j = {{"model", b.name}, {"ideal", b.ideal}};
  if (!b.ideal) {
    nlohmann::json rc = nlohmann::json::array();
    for (const auto& p : b.rc) rc.push_back({{"R_ohm", p.R_ohm}, {"tau_s", p.tau_s}});
    j.update({{"capacity_Ah", b.capacity_Ah},
              {"initial_soc", b.initial_soc},
              {"ocv_full_V", b.ocv(1.0)},
              {"ocv_empty_V", b.ocv(0.0)},
              {"cutoff_V", b.cutoff_V},
              {"cutoff_delay_s", b.cutoff_delay_s},
              {"R0_ohm", b.R0_ohm},
              {"rc_pairs", rc},
              {"peukert_exponent", b.peukert_exponent},
              {"rated_current_A", b.rated_current_A},
              {"charge_efficiency", b.charge_efficiency}});
  }
  if (m.enabled)
    j["mission"] = {{"repeat", m.repeat > 0 ? nlohmann::json(m.repeat) : nlohmann::json("until")},
                    {"until_soc", m.until_soc},
                    {"dwell_s", m.dwell_s},
                    {"standby_W", m.standby_W},
                    {"max_duration_s", m.max_duration_s},
                    {"mission_drive_s", cfg.profile.duration()}};
  return j;
}

nlohmann::json batteryJson(const BackendResult& r) {
  const BatteryReport& B = r.battery;
  const EnergyLedger& L = r.ledger;
  constexpr double kJPerWh = 3600.0;
  nlohmann::json missions = nlohmann::json::array();
  for (const auto& m : B.missions)
    missions.push_back({{"t_end_s", m.t_end_s},
                        {"soc", m.soc},
                        {"energy_Wh", m.energy_Wh},
                        {"min_voltage_V", m.min_voltage_V}});
  const double residual = L.batteryResidual_J();
  nlohmann::json j = {
      {"model", B.model},
      {"soc_start", B.soc_start},
      {"soc_end", B.soc_end},
      {"voltage_start_V", B.voltage_start_V},
      {"voltage_end_V", B.voltage_end_V},
      {"min_voltage_V", B.min_voltage_V},
      {"chemical_J", L.battery_chemical_J},
      {"terminal_J", B.terminal_J},
      {"internal_loss_J", L.battery_internal_loss_J},
      {"internal_heat_J", B.heat_J},
      {"polarisation_energy_change_J", B.polarisation_J},
      {"charge_inefficiency_J", B.charge_loss_J},
      {"standby_J", L.standby_J},
      {"brake_resistor_J", L.brake_resistor_J},
      {"residual_J", residual},
      {"residual_fraction",
       L.battery_chemical_J != 0 ? residual / std::abs(L.battery_chemical_J) : 0.0},
      {"collapsed", B.collapsed},
      {"emptied", B.emptied},
      {"time_to_empty_s", B.emptied ? nlohmann::json(B.time_to_empty_s) : nlohmann::json()},
      {"missions_completed", B.missions_completed},
      {"energy_per_mission_Wh",
       B.missions.empty()
           ? nlohmann::json()
           : nlohmann::json(B.missions.back().energy_Wh / static_cast<double>(B.missions.size()))},
      {"terminal_energy_Wh", B.terminal_J / kJPerWh},
      {"missions", missions}};
  return j;
}

nlohmann::json backendJson(const BackendResult& r) {
  nlohmann::json j = {
      {"duration_s", r.duration_s},
      {"distance_m", r.distance_m},
      {"peak_motor_current_A", r.peak_motor_current_A},
      {"peak_battery_current_A", r.peak_battery_current_A},
      {"charge_Ah", r.charge_Ah},
      {"regenerated_Ah", r.regenerated_Ah},
      {"net_charge_Ah", r.net_charge_Ah},
      {"energy_Wh", r.energy_Wh},
      {"regenerated_Wh", r.regenerated_Wh},
      {"paper_integrated_torque_Nms", r.paper_integrated_torque_Nms},
      {"paper_current_figure_As", r.paper_current_figure_As},
      {"final_pose",
       {{"x_m", r.final_pose.x_m},
        {"y_m", r.final_pose.y_m},
        {"theta_rad", r.final_pose.theta_rad}}},
      {"final_pose_error_m", r.final_pose_error_m},
      {"final_heading_error_rad", r.final_heading_error_rad},
      {"path_deviation_rms_m", r.path_deviation_rms_m},
      {"energy_ledger", ledgerJson(r.ledger)},
  };
  nlohmann::json sat = nlohmann::json::array();
  for (const auto& s : r.saturation)
    sat.push_back({{"wheel", wheelName(s.wheel)},
                   {"kind", s.kind},
                   {"t_start_s", s.t_start_s},
                   {"t_end_s", s.t_end_s}});
  j["saturation"] = {{"intervals", sat}, {"any", !r.saturation.empty()}};
  if (r.battery.present) j["battery"] = batteryJson(r);
  if (r.has_contact_stats)
    for (int k = 0; k < kWheels; ++k) {
      const WheelContactStats& w = r.wheel_contact[k];
      j["wheels"][wheelName(k)] = {{"mean_normal_force_N", w.mean_normal_force_N},
                                   {"slip_longitudinal_rms_m_s", w.slip_longitudinal_rms_m_s},
                                   {"slip_lateral_rms_m_s", w.slip_lateral_rms_m_s}};
    }
  j["verdict"] = verdictJson(r);
  return j;
}

namespace {
// The arrival time, or why there is none: the goal_missed or traction_exceeded warning's words,
// else the battery's.
nlohmann::json achievedJson(const BackendResult& r) {
  nlohmann::json j = {{"time_s", r.arrived ? nlohmann::json(r.arrival_time_s) : nlohmann::json()},
                      {"distance_m", r.distance_m}};
  if (r.arrived) return j;
  const std::string outside = "the run ended outside the goal tolerance";
  std::string why = outside;
  for (const RunWarning& w : r.warnings)
    if (w.kind == "goal_missed" || w.kind == "traction_exceeded")
      why = (w.kind == "goal_missed" ? "goal missed: " : "traction exceeded: ") + w.message;
  if (why == outside && r.battery.emptied)
    why = "the battery emptied before the robot reached its goal";
  j["time_s_missing"] = why;
  return j;
}
}  // namespace

nlohmann::json verdictJson(const BackendResult& r) {
  auto listed = [](const std::vector<RunWarning>& ws) {
    nlohmann::json a = nlohmann::json::array();
    for (const auto& x : ws) a.push_back({{"kind", x.kind}, {"message", x.message}});
    return a;
  };
  nlohmann::json j = {
      {"ok", r.warnings.empty()},
      {"warnings", listed(r.warnings)},
      {"commanded", {{"time_s", r.commanded_duration_s}, {"distance_m", r.commanded_distance_m}}},
      {"achieved", achievedJson(r)},
      {"final_speed_m_s", r.final_speed_m_s},
      {"final_yaw_rate_rad_s", r.final_yaw_rate_rad_s}};
  if (!r.notes.empty())
    j["notes"] = listed(r.notes);  // only when any: runs without keep their form
  return j;
}

nlohmann::json sizingJson(const MotorSizing& s) {
  nlohmann::json cases = nlohmann::json::array();
  for (const auto& p : s.cases)
    cases.push_back({{"case", sizingCaseName(p.kind)},
                     {"v_m_s", p.v_m_s},
                     {"w_rad_s", p.w_rad_s},
                     {"dv_m_s2", p.dv_m_s2},
                     {"dw_rad_s2", p.dw_rad_s2},
                     {"torque_needed_Nm", p.torque_needed_Nm},
                     {"speed_needed_rad_s", p.speed_needed_rad_s},
                     {"torque_available_Nm", p.torque_available_Nm},
                     {"speed_available_rad_s", p.speed_available_rad_s},
                     {"ok", p.ok}});
  return {{"what",
           "per motor, at its output shaft: the torque and speed the commanded profile's peaks ask "
           "(extended model, facing uphill) against the motor at the supply voltage"},
          {"supply_V", s.supply_V},
          {"motors", s.motors},
          {"wheels_per_motor", s.wheels_per_motor},
          {"stall_torque_Nm", s.stall_torque_Nm},
          {"no_load_speed_rad_s", s.no_load_speed_rad_s},
          {"undersized", s.undersized()},
          {"cases", cases}};
}

nlohmann::json inverseTotalsJson(const InverseTotals& t) {
  return {{"drive", driveName(t.drive)},
          {"motors", motorCount(t.drive)},
          {"duration_s", t.duration_s},
          {"paper_integrated_torque_Nms", t.paper_integrated_torque_Nms},
          {"paper_current_figure_As", t.paper_current_figure_As},
          {"charge_Ah", t.charge_Ah},
          {"energy_Wh", t.energy_Wh},
          {"peak_motor_current_A", t.peak_motor_current_A},
          {"peak_motor_voltage_V", t.peak_motor_voltage_V},
          {"within_supply", t.within_supply},
          {"within_current_limit", t.within_current_limit}};
}

nlohmann::json feasibilityJson(const Feasibility& f) {
  nlohmann::json j = {
      {"what",
       "largest common scale s of the motion limits (v, a, w, alpha) at which motor sizing "
       "passes, the floor's friction carries the route and the extended analytic model keeps "
       "every motor within its voltage and current limits; checked once with contact physics"},
      {"saturates_as_given", f.saturates_as_given},
      {"max_scale", f.max_scale},
      {"bounded", f.bounded},
      {"bound_by", f.bound_by},
      {"physics_saturates_at_max_scale", f.physics_saturates_at_max}};
  if (f.max_scale > 0)
    j["limits_at_max_scale"] = {{"v_max_m_s", f.limits_at_max.v_max_m_s},
                                {"a_max_m_s2", f.limits_at_max.a_max_m_s2},
                                {"w_max_rad_s", f.limits_at_max.w_max_rad_s},
                                {"alpha_max_rad_s2", f.limits_at_max.alpha_max_rad_s2}};
  return j;
}

nlohmann::json summaryJson(const ScenarioRun& run, const std::string& paths_from) {
  const Scenario& sc = *run.scenario;
  nlohmann::json j;
  j["scenario"] = sc.run.name;
  j["parameters"] = paramsJson(sc, paths_from);
  // What loading the URDF rewrote, assumed and found implausible (model/robot_tree.h,
  // model/plausibility.h), in words.
  const RobotModel& robot = sc.run.robot;
  nlohmann::json robot_warnings = robot.description.warnings;
  for (const auto& w : robot.warnings) robot_warnings.push_back(w);
  j["robot_file"] = {{"notes", robot.description.notes},
                     {"assumptions", robot.description.assumptions},
                     {"warnings", robot_warnings}};
  nlohmann::json events = nlohmann::json::array();
  for (const auto& e : sc.run.profile.events())
    events.push_back({{"t_s", e.t_s}, {"label", e.label}});
  j["profile"] = {{"duration_s", sc.run.profile.duration()}, {"events", events}};
  const DriveTopology drive = sc.run.drive;
  j["drive"] = {{"topology", driveName(drive)},
                {"motors", motorCount(drive)},
                {"wheels_per_motor", wheelsPerMotor(drive)},
                {"what", drive == DriveTopology::PerSide
                             ? "one motor a side drives both of its wheels through a chain or belt "
                               "(both at one speed)"
                             : "one motor a wheel"}};
  j["sizing"] = sizingJson(run.sizing);
  j["sizing"]["derived_defaults"] = sc.derived_defaults;
  j["paper_block"] = inverseTotalsJson(run.paper_block);
  if (batteryAccounting(sc.run)) j["battery_and_mission"] = batteryParamsJson(sc.run);
  j["paper_block"]["what"] =
      "the paper's Simulink block: eqs (16)-(21) on the commanded profile, integrated |torque|";
  for (const auto& r : run.results) j["backends"][r.backend] = backendJson(r);
  for (const BackendDifference& d : run.differences) {
    const std::string of = d.of.name(), against = d.against.name();
    j["differences"][of + " vs " + against] = {
        {"duration_s", d.duration_s},
        {"charge_Ah", d.charge_Ah},
        {"charge_relative", d.charge_relative},
        {"energy_Wh", d.energy_Wh},
        {"energy_relative", d.energy_relative},
        {"peak_motor_current_A", d.peak_motor_current_A},
        {"paper_integrated_torque_relative", d.paper_integrated_torque_relative},
        {"final_pose_distance_m", d.final_pose_distance_m},
        {"path_deviation_rms_m",
         {{of, d.path_deviation_rms_of_m}, {against, d.path_deviation_rms_against_m}}},
    };
  }
  auto listed = [](const std::vector<ScenarioWarning>& ws) {
    nlohmann::json a = nlohmann::json::array();
    for (const ScenarioWarning& w : ws)
      a.push_back(
          {{"backend", w.backend}, {"kind", w.warning.kind}, {"message", w.warning.message}});
    return a;
  };
  const nlohmann::json warnings = listed(run.warnings());
  j["verdict"] = {{"ok", warnings.empty()}, {"warnings", warnings}, {"notes", listed(run.notes())}};
  if (run.feasibility) j["feasibility"] = feasibilityJson(*run.feasibility);
  return j;
}

}  // namespace amr
