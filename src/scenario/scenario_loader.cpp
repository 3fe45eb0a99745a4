#include <algorithm>
#include <cctype>
#include <cmath>
#include <map>
#include <set>

#include "common/input_limits.h"
#include "common/units.h"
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
    // A list names no heading or action: one waypoint would be a route that does nothing (a
    // turn or an action in place is a VDA 5050 order of one node).
    if (out.route.waypoints_m.size() < 2)
      throw InputError(route.at(keys[0]),
                       "at least 2 waypoints [[x, y], ...] (a turn or an action in place: a "
                       "vda5050_order of one node)",
                       std::to_string(out.route.waypoints_m.size()));
    return out;
  }
  const bool order = route.has(keys[1]);
  const char* key = order ? keys[1] : keys[2];
  return referenced(resolveRelative(scenario_file, route.text(key)), route.at(key),
                    order ? readVda5050Order : readWaypointCsv);
}

// route.action_durations_s: each action's time at rest by its type; a blocking action whose
// type is not given takes none, and a note says so.
void applyActionDurations(const YamlMap& durations, ScenarioSpec& spec) {
  for (const std::string& type : durations.keys())
    spec.action_durations_s[type] = durations.number(type, paramRange("route.action_durations_s"));
  durations.finish();
  Route& route = spec.route;
  for (const std::string& type : setActionDurations(spec.action_durations_s, route.actions))
    route.notes.push_back(timelessActionNote(type));
}

// robot.motor_params: the datasheet's derived values replaced where given.
MotorOverrides motorOverrides(const YamlMap& m) {
  MotorOverrides o;
  if (m.has("winding_resistance_ohm")) o.Ra_ohm = paramNumber(m, "winding_resistance_ohm");
  if (m.has("friction_torque_Nm")) o.friction_torque_Nm = paramNumber(m, "friction_torque_Nm");
  if (m.has("torque_constant_Nm_per_A"))
    o.torque_constant_Nm_per_A = paramNumber(m, "torque_constant_Nm_per_A");
  if (m.has("gear_efficiency")) o.gear_efficiency = paramNumber(m, "gear_efficiency");
  m.finish();
  return o;
}

// robot: the files, the drive, the adjustments; the options the URDF is read with.
UrdfOptions readRobot(const YamlMap& y, ScenarioSpec& spec) {
  const YamlMap robot = y.map("robot");
  RunConfig& run = spec.given_run;
  spec.urdf_path = resolveRelative(spec.source, robot.text("urdf"));
  spec.motor_path = resolveRelative(spec.source, robot.text("motor"));
  run.viscous_N_s_per_m = paramNumber(robot, "viscous_N_s_per_m", run.viscous_N_s_per_m);
  const UrdfOptions urdf_options = urdfOptions(robot, spec.source);
  run.drive = paramEnum(robot, "drive", run.drive, driveName);
  RobotAdjustments& adjust = spec.robot_adjustments;
  adjust.payload_kg = paramNumber(robot, "payload_kg", adjust.payload_kg);
  adjust.com_offset_x_m = paramNumber(robot, "com_offset_x_m", adjust.com_offset_x_m);
  adjust.com_offset_y_m = paramNumber(robot, "com_offset_y_m", adjust.com_offset_y_m);
  adjust.wheel_radius_scale = paramNumber(robot, "wheel_radius_scale", adjust.wheel_radius_scale);
  spec.motor_params = motorOverrides(robot.map("motor_params"));
  robot.finish();
  return urdf_options;
}

void readFloor(const YamlMap& y, ScenarioSpec& spec) {
  const YamlMap floor = y.map("floor");
  FloorParams& f = spec.given_run.floor;
  f.lateral_friction = paramNumber(floor, "lateral_friction", f.lateral_friction);
  f.rolling_friction_m = paramNumber(floor, "rolling_friction_m", f.rolling_friction_m);
  f.slip_velocity_m_s = paramNumber(floor, "slip_velocity_m_s", f.slip_velocity_m_s);
  if (floor.has("grade_percent"))  // in the file's units; absent, FloorParams' own
    f.grade_rad = std::atan(0.01 * paramNumber(floor, "grade_percent"));
  if (floor.has("grade_heading_deg"))
    f.grade_heading_rad = degToRad(paramNumber(floor, "grade_heading_deg"));
  spec.at.run.floor_friction = floor.at("lateral_friction");
  floor.finish();
}

void readRoute(const YamlMap& y, ScenarioSpec& spec) {
  const YamlMap route = y.map("route");
  const RouteFile file = routeGeometry(route, spec.source);
  spec.route = file.route;
  spec.route.strategy = paramEnum(route, "strategy", spec.route.strategy, strategyName);
  spec.route.corner_radius_m = paramNumber(route, "corner_radius_m", spec.route.corner_radius_m);
  spec.route.reference_point =
      paramEnum(route, "reference_point", spec.route.reference_point, referencePointName);
  spec.route.allow_for_slide = route.flag("allow_for_slide", spec.route.allow_for_slide);
  if (route.has("reference_point") || route.has("allow_for_slide"))
    spec.at.route_plan =
        route.at(route.has("allow_for_slide") ? "allow_for_slide" : "reference_point");
  if (route.has("start_heading_deg"))
    spec.route.start_heading_rad = degToRad(paramNumber(route, "start_heading_deg"));
  applyActionDurations(route.map("action_durations_s"), spec);
  const char* key = route.has("vda5050_order")   ? "vda5050_order"
                    : route.has("waypoints_csv") ? "waypoints_csv"
                                                 : "waypoints_m";
  spec.at.route = route.at(key);
  spec.at.waypoint_at = file.waypoint_at;
  route.finish();
}

void readLimits(const YamlMap& y, ScenarioSpec& spec) {
  const YamlMap lim = y.map("limits");
  MotionLimits& l = spec.limits;
  l.v_max_m_s = paramNumber(lim, "v_max_m_s", l.v_max_m_s);
  l.a_max_m_s2 = paramNumber(lim, "a_max_m_s2", l.a_max_m_s2);
  l.w_max_rad_s = paramNumber(lim, "w_max_rad_s", l.w_max_rad_s);
  l.alpha_max_rad_s2 = paramNumber(lim, "alpha_max_rad_s2", l.alpha_max_rad_s2);
  spec.at.run.leg_limits = lim.at("v_max_m_s");
  spec.at.run.turn_limits = lim.at("w_max_rad_s");
  lim.finish();
}

// driver, battery, mission: the supply and what draws on it.
void readPower(const YamlMap& y, ScenarioSpec& spec) {
  RunConfig& run = spec.given_run;
  const YamlMap drv = y.map("driver");
  spec.given.supply_V = drv.has("supply_V");  // else the motor's rated voltage
  if (spec.given.supply_V) run.driver.supply_V = paramNumber(drv, "supply_V");
  run.driver.current_limit_A = paramNumber(drv, "current_limit_A", run.driver.current_limit_A);
  drv.finish();
  spec.battery_path = readBatterySection(y, spec.source, run);
  if (!run.battery.model.ideal && spec.given.supply_V)  // the battery is the driver's supply
    throw InputError(drv.at("supply_V"),
                     "no supply_V with a battery model (its terminal "
                     "voltage is the driver's supply)");
  readMissionSection(y, run);
}

void readController(const YamlMap& y, ScenarioSpec& spec) {
  RunConfig& run = spec.given_run;
  const YamlMap ctl = y.map("controller");
  // Absent gains are derived from the motor and the robot when resolved (derived_gains.h).
  spec.given.Kp = ctl.has("Kp_V_per_rad_s");
  spec.given.Ki = ctl.has("Ki_V_per_rad");
  if (spec.given.Kp) run.gains.Kp_V_per_rad_s = paramNumber(ctl, "Kp_V_per_rad_s");
  if (spec.given.Ki) run.gains.Ki_V_per_rad = paramNumber(ctl, "Ki_V_per_rad");
  const std::string ff =
      paramChoice(ctl, "feedforward", run.use_feedforward ? variantName(run.feedforward) : "none");
  run.use_feedforward = ff != "none";
  if (run.use_feedforward) run.feedforward = variantNamed(ff);
  const YamlMap trk = ctl.map("pose_tracking");
  PoseTrackingGains& t = run.tracking;
  t.k_x_per_s = paramNumber(trk, "k_x_per_s", t.k_x_per_s);
  t.k_y_per_m2 = paramNumber(trk, "k_y_per_m2", t.k_y_per_m2);
  t.k_theta_per_m = paramNumber(trk, "k_theta_per_m", t.k_theta_per_m);
  t.deadband_m = paramNumber(trk, "deadband_m", t.deadband_m);
  t.deadband_rad = paramNumber(trk, "deadband_rad", t.deadband_rad);
  trk.finish();
  ctl.finish();
}

void readPhysics(const YamlMap& y, ScenarioSpec& spec) {
  const YamlMap phy = y.map("physics");
  PhysicsSettings& p = spec.given_run.physics;
  spec.given.contact_law = phy.has("contact_law");
  spec.given.contact_stiffness = phy.has("contact_stiffness_N_per_m");
  spec.given.contact_damping = phy.has("contact_damping_N_s_per_m");
  p.contact_law = paramEnum(phy, "contact_law", p.contact_law, contactLawName);
  p.longitudinal_friction_ratio =
      paramNumber(phy, "longitudinal_friction_ratio", p.longitudinal_friction_ratio);
  if (p.contact_law != ContactLaw::Ellipse && p.longitudinal_friction_ratio != 1.0)
    throw InputError(phy.at("longitudinal_friction_ratio"),
                     "contact_law: ellipse (the circle and the pyramid grip alike both ways)");
  p.contact_stiffness_N_per_m =
      paramNumber(phy, "contact_stiffness_N_per_m", p.contact_stiffness_N_per_m);
  p.contact_damping_N_s_per_m =
      paramNumber(phy, "contact_damping_N_s_per_m", p.contact_damping_N_s_per_m);
  p.solver_iterations = paramInteger(phy, "solver_iterations", p.solver_iterations);
  p.settle_s = paramNumber(phy, "settle_s", p.settle_s);
  spec.at.run.contact_stiffness = phy.at("contact_stiffness_N_per_m");
  spec.at.run.contact_damping = phy.at("contact_damping_N_s_per_m");
  phy.finish();
}

void readPictures(const YamlMap& y, PictureOptions& pictures) {
  const YamlMap pic = y.map("pictures");
  pictures.width_px = paramInteger(pic, "width_px", pictures.width_px);
  pictures.height_px = paramInteger(pic, "height_px", pictures.height_px);
  pictures.extra_times_s = paramNumbers(pic, "times_s");
  if (pic.has("camera_distance_m"))  // absent: from the robot's size
    pictures.camera_distance_m = paramNumber(pic, "camera_distance_m");
  pictures.camera_elevation_deg =
      paramNumber(pic, "camera_elevation_deg", pictures.camera_elevation_deg);
  pictures.camera_azimuth_deg = paramNumber(pic, "camera_azimuth_deg", pictures.camera_azimuth_deg);
  pictures.fov_deg = paramNumber(pic, "fov_deg", pictures.fov_deg);
  pictures.video = pic.flag("video", pictures.video);
  pictures.video_speed = paramNumber(pic, "video_speed", pictures.video_speed);
  pic.finish();
}

void readSim(const YamlMap& y, ScenarioSpec& spec) {
  RunConfig& run = spec.given_run;
  const YamlMap sim = y.map("sim");
  run.dt_s = paramNumber(sim, "dt_s", run.dt_s);
  run.log_interval_s = paramNumber(sim, "log_interval_s", run.log_interval_s);
  run.world.gravity_m_s2 = paramNumber(sim, "gravity_m_s2", run.world.gravity_m_s2);
  if (run.log_interval_s < run.dt_s)
    throw InputError(sim.at("log_interval_s"), "a log interval >= dt_s");
  spec.at.run.dt = sim.at("dt_s");
  spec.at.run.dt_default = !sim.has("dt_s");
  spec.at.run.log_interval = sim.at("log_interval_s");
  sim.finish();
}

}  // namespace

ScenarioSpec readScenarioSpec(const TextFile& f, const LoadOptions& options) {
  const size_t first = f.text.find_first_not_of(" \t\r\n");
  if (first != std::string::npos && f.text[first] == '<')
    throw InputError({f.name, 1, ""},
                     "a scenario YAML; this is XML (a URDF?): `amrtwin init --urdf " + f.name +
                         " --out scenario.yaml` writes a scenario for a URDF");
  const YamlMap y(parseYaml(f.text, f.name), f.name, "");
  ScenarioSpec spec;
  spec.source = f.name;
  spec.options = options;
  spec.given_run.name = safeName(y.text("name"), y.at("name"));
  const UrdfOptions urdf_options = readRobot(y, spec);
  readFloor(y, spec);
  readRoute(y, spec);
  readLimits(y, spec);
  readPower(y, spec);
  readController(y, spec);
  readPhysics(y, spec);
  readPictures(y, spec.pictures);
  readSim(y, spec);
  y.finish();

  // Everything is read: now the files it points to.
  const YamlMap robot = y.map("robot");
  spec.urdf = referenced(spec.urdf_path, robot.at("urdf"), readText);
  spec.datasheet = referenced(spec.motor_path, robot.at("motor"), loadMotorDatasheet);
  spec.urdf_description = loadUrdf(spec.urdf.text, spec.urdf.name, urdf_options);
  return spec;
}

Scenario loadScenario(const std::string& path, const LoadOptions& options) {
  return loadScenarioText(readText(path), options);
}

Scenario loadScenarioText(const TextFile& f, const LoadOptions& options) {
  return resolve(readScenarioSpec(f, options));
}

}  // namespace amr
