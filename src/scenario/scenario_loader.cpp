#include <algorithm>
#include <cctype>
#include <cmath>
#include <map>
#include <set>

#include "common/input_limits.h"
#include "control/derived_gains.h"
#include "io/battery_loader.h"
#include "io/datasheet_loader.h"
#include "io/embedded.h"
#include "io/vda5050_order.h"
#include "io/waypoint_csv.h"
#include "io/yaml_reader.h"
#include "scenario/param_read.h"
#include "scenario/robot_inputs.h"
#include "scenario/run_checks.h"
#include "scenario/scenario.h"
#include "trajectory/mission_profile.h"
#include "urdf/urdf_loader.h"

namespace amr {

namespace {

// The feed-forward setting's name: a variant's, or "none".
std::string feedforwardName(const RunConfig& run) {
  return run.use_feedforward ? variantName(run.feedforward) : "none";
}

// The name becomes a folder under --out: no separators, no "..", nothing hidden, nothing empty.
std::string safeName(const std::string& name, const InputLocation& where) {
  const auto allowed = [](unsigned char c) {
    return std::isalnum(c) || c == '.' || c == '_' || c == '-';
  };
  const bool ok = !name.empty() && name.size() <= limits::kMaxNameLength &&
                  std::isalnum(static_cast<unsigned char>(name[0])) &&
                  std::all_of(name.begin(), name.end(), allowed);
  if (!ok)
    throw InputError(where,
                     "a name of 1 to " + std::to_string(limits::kMaxNameLength) +
                         " characters [A-Za-z0-9][A-Za-z0-9._-]* (it names a folder in --out)",
                     "'" + name + "'");
  return name;
}

// read(path) of a file the scenario names at `from`: a file that cannot be read at all is
// refused at the scenario's line.
template <class Read>
auto referenced(const std::string& path, const InputLocation& from, Read read) {
  try {
    return read(path);
  } catch (const InputError& e) {
    if (e.where().file != path || e.where().line != 0) throw;
    throw InputError(from, e.expected(), "'" + path + "'");
  }
}

// Gains the scenario does not give, by the rule of control/derived_gains.h, within the gains'
// ranges.
void deriveAbsentGains(Scenario& sc, bool kp_given, bool ki_given) {
  if (kp_given && ki_given) return;
  RunConfig& run = sc.run;
  const double J = motorLoopInertia_kgm2(lumpedAnalytic(run, run.variant), run.drive);
  const InputLocation where{sc.motor_path, 0, "controller gains derived from this motor"};
  if (!kp_given) {
    run.gains.Kp_V_per_rad_s = requireInRange(derivedGains(run.motor, J).Kp_V_per_rad_s, where,
                                              limits::kSpeedGain_V_per_rad_s);
    sc.derived_defaults.push_back("controller.Kp_V_per_rad_s = n*Ke");
  }
  if (!ki_given) {
    run.gains.Ki_V_per_rad =
        requireInRange(run.gains.Kp_V_per_rad_s / mechanicalTimeConstant_s(run.motor, J), where,
                       limits::kIntegralGain_V_per_rad);
    sc.derived_defaults.push_back("controller.Ki_V_per_rad = Kp/tau_m, tau_m = J*Ra/(Kt*Ke)");
  }
}

// The route's waypoints: in the scenario (waypoints_m), or from a file beside it (a VDA 5050
// order, a waypoint CSV; src/io/vda5050_order.h, waypoint_csv.h).
RouteFile routeGeometry(const YamlMap& route, const std::string& scenario_file) {
  const char* keys[] = {"waypoints_m", "vda5050_order", "waypoints_csv"};
  const int given = route.has(keys[0]) + route.has(keys[1]) + route.has(keys[2]);
  if (given != 1)
    throw InputError(route.here(), "exactly one of waypoints_m, vda5050_order, waypoints_csv",
                     std::to_string(given) + " given");
  RouteFile out;
  if (route.has(keys[0])) {
    out.route.waypoints_m = paramPoints(route, keys[0]);
    return out;
  }
  const bool order = route.has(keys[1]);
  const char* key = order ? keys[1] : keys[2];
  return referenced(resolveRelative(scenario_file, route.text(key)), route.at(key),
                    order ? readVda5050Order : readWaypointCsv);
}

// route.action_durations_s: each action's time at rest by its type; a blocking action whose
// type is not given takes none, and a note says so.
void applyActionDurations(const YamlMap& durations, Route& route) {
  std::map<std::string, double> by_type;
  for (const std::string& type : durations.keys())
    by_type[type] = durations.number(type, paramRange("route.action_durations_s"));
  durations.finish();
  std::set<std::string> timeless;
  for (RouteAction& a : route.actions) {
    const auto it = by_type.find(a.type);
    if (it != by_type.end())
      a.duration_s = it->second;
    else if (a.blocking != ActionBlocking::None)
      timeless.insert(a.type);
  }
  for (const std::string& type : timeless)
    route.notes.push_back("action '" + type +
                          "' blocks the robot but is given no time: it takes 0 s here (set "
                          "route.action_durations_s." +
                          type + ")");
}

// robot.motor_params: the datasheet's derived values replaced where given. The torque constant
// Kt = η·Ke: given with or without η, Ke follows from both.
void overrideMotor(const YamlMap& m, MotorParams& motor) {
  motor.Ra_ohm = paramNumber(m, "winding_resistance_ohm", motor.Ra_ohm);
  motor.friction_torque_Nm = paramNumber(m, "friction_torque_Nm", motor.friction_torque_Nm);
  if (!m.has("torque_constant_Nm_per_A") && !m.has("gear_efficiency")) return;
  const double kt = paramNumber(m, "torque_constant_Nm_per_A", motor.Kt_Nm_per_A());
  motor.efficiency = paramNumber(m, "gear_efficiency", motor.efficiency);
  motor.Ke_V_s_per_rad = kt / motor.efficiency;
}

}  // namespace

Scenario loadScenario(const std::string& path, const LoadOptions& options) {
  return loadScenarioText(readText(path), options);
}

Scenario loadScenarioText(const TextFile& f, const LoadOptions& options) {
  const size_t first = f.text.find_first_not_of(" \t\r\n");
  if (first != std::string::npos && f.text[first] == '<')
    throw InputError({f.name, 1, ""},
                     "a scenario YAML; this is XML (a URDF?): `amrtwin init --urdf " + f.name +
                         " --out scenario.yaml` writes a scenario for a URDF");
  const YamlMap y(parseYaml(f.text, f.name), f.name, "");
  Scenario sc;
  sc.source = f.name;
  sc.options = options;
  RunConfig& run = sc.run;
  run.name = safeName(y.text("name"), y.at("name"));

  const YamlMap robot = y.map("robot");
  sc.urdf_path = resolveRelative(f.name, robot.text("urdf"));
  sc.motor_path = resolveRelative(f.name, robot.text("motor"));
  run.viscous_N_s_per_m = paramNumber(robot, "viscous_N_s_per_m", run.viscous_N_s_per_m);
  const UrdfOptions urdf_options = urdfOptions(robot, f.name);
  run.drive = paramEnum(robot, "drive", run.drive, driveName);
  RobotAdjustments& adjust = sc.robot_adjustments;
  adjust.payload_kg = paramNumber(robot, "payload_kg", adjust.payload_kg);
  adjust.com_offset_x_m = paramNumber(robot, "com_offset_x_m", adjust.com_offset_x_m);
  adjust.com_offset_y_m = paramNumber(robot, "com_offset_y_m", adjust.com_offset_y_m);
  adjust.wheel_radius_scale = paramNumber(robot, "wheel_radius_scale", adjust.wheel_radius_scale);
  const YamlMap motor_params = robot.map("motor_params");
  robot.finish();

  const YamlMap floor = y.map("floor");
  run.floor.lateral_friction = paramNumber(floor, "lateral_friction", run.floor.lateral_friction);
  run.floor.rolling_friction_m =
      paramNumber(floor, "rolling_friction_m", run.floor.rolling_friction_m);
  if (floor.has("grade_percent"))  // in the file's units; absent, FloorParams' own
    run.floor.grade_rad = std::atan(0.01 * paramNumber(floor, "grade_percent"));
  if (floor.has("grade_heading_deg"))
    run.floor.grade_heading_rad = paramNumber(floor, "grade_heading_deg") * M_PI / 180;
  floor.finish();

  const YamlMap route = y.map("route");
  const RouteFile route_file = routeGeometry(route, f.name);
  sc.route = route_file.route;
  sc.route.strategy = paramEnum(route, "strategy", sc.route.strategy, strategyName);
  sc.route.corner_radius_m = paramNumber(route, "corner_radius_m", sc.route.corner_radius_m);
  if (route.has("start_heading_deg"))
    sc.route.start_heading_rad = paramNumber(route, "start_heading_deg") * M_PI / 180;
  applyActionDurations(route.map("action_durations_s"), sc.route);
  route.finish();

  const YamlMap lim = y.map("limits");
  sc.limits.v_max_m_s = paramNumber(lim, "v_max_m_s", sc.limits.v_max_m_s);
  sc.limits.a_max_m_s2 = paramNumber(lim, "a_max_m_s2", sc.limits.a_max_m_s2);
  sc.limits.w_max_rad_s = paramNumber(lim, "w_max_rad_s", sc.limits.w_max_rad_s);
  sc.limits.alpha_max_rad_s2 = paramNumber(lim, "alpha_max_rad_s2", sc.limits.alpha_max_rad_s2);
  lim.finish();

  const YamlMap drv = y.map("driver");
  const bool supply_given = drv.has("supply_V");  // else the motor's rated voltage
  if (supply_given) run.driver.supply_V = paramNumber(drv, "supply_V");
  run.driver.current_limit_A = paramNumber(drv, "current_limit_A", run.driver.current_limit_A);
  drv.finish();

  sc.battery_path = readBatterySection(y, f.name, run);
  if (!run.battery.model.ideal) {  // the battery is the driver's supply
    if (drv.has("supply_V"))
      throw InputError(drv.at("supply_V"),
                       "no supply_V with a battery model (its terminal "
                       "voltage is the driver's supply)");
    run.driver.supply_V = run.battery.model.ocv(run.battery.model.initial_soc);
  }
  readMissionSection(y, run);

  const YamlMap ctl = y.map("controller");
  // Absent gains are derived from the motor and the robot once both are read (derived_gains.h).
  const bool kp_given = ctl.has("Kp_V_per_rad_s"), ki_given = ctl.has("Ki_V_per_rad");
  if (kp_given) run.gains.Kp_V_per_rad_s = paramNumber(ctl, "Kp_V_per_rad_s");
  if (ki_given) run.gains.Ki_V_per_rad = paramNumber(ctl, "Ki_V_per_rad");
  const std::string ff = paramChoice(ctl, "feedforward", feedforwardName(run));
  run.use_feedforward = ff != "none";
  if (run.use_feedforward) run.feedforward = ff == "paper" ? Variant::Paper : Variant::Extended;
  const YamlMap trk = ctl.map("pose_tracking");
  run.tracking.k_x_per_s = paramNumber(trk, "k_x_per_s", run.tracking.k_x_per_s);
  run.tracking.k_y_per_m2 = paramNumber(trk, "k_y_per_m2", run.tracking.k_y_per_m2);
  run.tracking.k_theta_per_m = paramNumber(trk, "k_theta_per_m", run.tracking.k_theta_per_m);
  run.tracking.deadband_m = paramNumber(trk, "deadband_m", run.tracking.deadband_m);
  run.tracking.deadband_rad = paramNumber(trk, "deadband_rad", run.tracking.deadband_rad);
  trk.finish();
  ctl.finish();

  const YamlMap phy = y.map("physics");
  run.physics.contact_law = paramEnum(phy, "contact_law", run.physics.contact_law, contactLawName);
  run.physics.longitudinal_friction_ratio =
      paramNumber(phy, "longitudinal_friction_ratio", run.physics.longitudinal_friction_ratio);
  if (run.physics.contact_law != ContactLaw::Ellipse &&
      run.physics.longitudinal_friction_ratio != 1.0)
    throw InputError(phy.at("longitudinal_friction_ratio"),
                     "contact_law: ellipse (the circle and the pyramid grip alike both ways)");
  run.physics.contact_stiffness_N_per_m =
      paramNumber(phy, "contact_stiffness_N_per_m", run.physics.contact_stiffness_N_per_m);
  run.physics.contact_damping_N_s_per_m =
      paramNumber(phy, "contact_damping_N_s_per_m", run.physics.contact_damping_N_s_per_m);
  run.physics.solver_iterations =
      paramInteger(phy, "solver_iterations", run.physics.solver_iterations);
  run.physics.settle_s = paramNumber(phy, "settle_s", run.physics.settle_s);
  phy.finish();

  const YamlMap pic = y.map("pictures");
  sc.pictures.width_px = paramInteger(pic, "width_px", sc.pictures.width_px);
  sc.pictures.height_px = paramInteger(pic, "height_px", sc.pictures.height_px);
  sc.pictures.extra_times_s = paramNumbers(pic, "times_s");
  if (pic.has("camera_distance_m"))  // absent: from the robot's size
    sc.pictures.chase_distance_m = paramNumber(pic, "camera_distance_m");
  sc.pictures.elevation_deg = paramNumber(pic, "camera_elevation_deg", sc.pictures.elevation_deg);
  sc.pictures.azimuth_deg = paramNumber(pic, "camera_azimuth_deg", sc.pictures.azimuth_deg);
  sc.pictures.fov_y_deg = paramNumber(pic, "fov_deg", sc.pictures.fov_y_deg);
  sc.pictures.video = pic.flag("video", sc.pictures.video);
  sc.pictures.video_speed = paramNumber(pic, "video_speed", sc.pictures.video_speed);
  pic.finish();

  const YamlMap sim = y.map("sim");
  run.dt_s = paramNumber(sim, "dt_s", run.dt_s);
  run.log_interval_s = paramNumber(sim, "log_interval_s", run.log_interval_s);
  run.world.gravity_m_s2 = paramNumber(sim, "gravity_m_s2", run.world.gravity_m_s2);
  if (run.log_interval_s < run.dt_s)
    throw InputError(sim.at("log_interval_s"), "a log interval >= dt_s");
  sim.finish();
  y.finish();

  // Everything is read: now the files it points to, then the derived model.
  const TextFile urdf = referenced(sc.urdf_path, robot.at("urdf"), readText);
  sc.datasheet = referenced(sc.motor_path, robot.at("motor"), loadMotorDatasheet);
  sc.motor_derivation = deriveMotor(sc.datasheet);
  run.motor = sc.motor_derivation.params;
  overrideMotor(motor_params, run.motor);
  motor_params.finish();
  if (!supply_given) {
    run.driver.supply_V = requireInRange(
        sc.datasheet.nominal_voltage_V, {sc.motor_path, 0, "nominal_voltage_V"}, limits::kSupply_V);
    sc.derived_defaults.push_back("driver.supply_V: the motor's nominal_voltage_V");
  }
  requireInRange(run.motor.efficiency,
                 {sc.motor_path, 0,
                  "gearbox efficiency Kt/Ke from stall_torque, stall_current_A, no_load_speed_rpm"},
                 limits::kGearboxEfficiency);
  if (sc.datasheet.quoted_torque_constant_Nm_per_A)
    run.paper_torque_constant_Nm_per_A = *sc.datasheet.quoted_torque_constant_Nm_per_A;
  else
    run.paper_torque_constant_Nm_per_A = run.motor.Kt_Nm_per_A();

  sc.urdf_description = loadUrdf(urdf.text, urdf.name, urdf_options);
  try {
    RobotModel model = buildRobotModel(adjustedDescription(sc.urdf_description, adjust));
    applyRobotContact(model, phy, run);
    run.robot = std::move(model);
  } catch (const InputError& e) {
    throw withUrdfLine(e, urdf.text);
  }
  deriveAbsentGains(sc, kp_given, ki_given);

  try {
    run.profile = drivenProfile(sc.route, sc.limits, run.mission.enabled);
  } catch (const RouteError& e) {
    const bool located = e.waypoint >= 0 && e.waypoint < int(route_file.waypoint_at.size());
    const char* key = route.has("vda5050_order")   ? "vda5050_order"
                      : route.has("waypoints_csv") ? "waypoints_csv"
                                                   : "waypoints_m";
    throw InputError(located ? route_file.waypoint_at[e.waypoint] : route.at(key),
                     "a route the limits can drive", e.what());
  }
  run.start = {sc.route.waypoints_m[0].x(), sc.route.waypoints_m[0].y(), startHeading(sc.route)};
  checkRun(run,
           {sim.at("dt_s"), sim.at("log_interval_s"), lim.at("v_max_m_s"), lim.at("w_max_rad_s"),
            phy.at("contact_stiffness_N_per_m"), phy.at("contact_damping_N_s_per_m"),
            floor.at("lateral_friction")},
           options.allow_large);
  return sc;
}

}  // namespace amr
