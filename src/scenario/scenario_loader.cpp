#include "scenario/scenario.h"

#include "io/embedded.h"
#include "motor/datasheet_loader.h"
#include "scenario/yaml_reader.h"
#include "urdf/urdf_loader.h"

namespace amr {

namespace {

Variant variantFrom(const std::string& s) { return s == "paper" ? Variant::Paper : Variant::Extended; }

}  // namespace

Scenario loadScenario(const std::string& path) {
  const TextFile f = readText(path);
  const YamlMap y(parseYaml(f.text, f.name), f.name, "");
  Scenario sc;
  sc.source = f.name;
  RunConfig& run = sc.run;
  run.name = y.text("name");

  const YamlMap robot = y.map("robot");
  sc.urdf_path = resolveRelative(f.name, robot.text("urdf"));
  sc.motor_path = resolveRelative(f.name, robot.text("motor"));
  const double viscous = robot.nonNegative("viscous_N_s_per_m", 0.0);
  robot.finish();

  const YamlMap floor = y.map("floor");
  run.floor.lateral_friction = floor.positive("lateral_friction", 1.0);
  run.floor.rolling_friction_m = floor.nonNegative("rolling_friction_m", 0.0);
  floor.finish();

  const YamlMap route = y.map("route");
  sc.route.strategy = route.choice("strategy", {"sharp", "smooth"}, "sharp") == "sharp" ? Strategy::Sharp : Strategy::Smooth;
  sc.route.waypoints_m = route.points("waypoints_m");
  sc.route.corner_radius_m = route.positive("corner_radius_m", 0.1);
  route.finish();

  const YamlMap lim = y.map("limits");
  sc.limits.v_max_m_s = lim.positive("v_max_m_s", sc.limits.v_max_m_s);
  sc.limits.a_max_m_s2 = lim.positive("a_max_m_s2", sc.limits.a_max_m_s2);
  sc.limits.w_max_rad_s = lim.positive("w_max_rad_s", sc.limits.w_max_rad_s);
  sc.limits.alpha_max_rad_s2 = lim.positive("alpha_max_rad_s2", sc.limits.alpha_max_rad_s2);
  lim.finish();

  const YamlMap drv = y.map("driver");
  run.driver.supply_V = drv.positive("supply_V", 12.0);
  run.driver.current_limit_A = drv.positive("current_limit_A", run.driver.current_limit_A);
  drv.finish();

  const YamlMap bat = y.map("battery");
  run.battery.accepts_regeneration = bat.flag("accepts_regeneration", true);
  bat.finish();

  const YamlMap ctl = y.map("controller");
  run.gains.Kp_V_per_rad_s = ctl.nonNegative("Kp_V_per_rad_s", run.gains.Kp_V_per_rad_s);
  run.gains.Ki_V_per_rad = ctl.nonNegative("Ki_V_per_rad", run.gains.Ki_V_per_rad);
  const std::string ff = ctl.choice("feedforward", {"paper", "extended", "none"}, "extended");
  run.use_feedforward = ff != "none";
  run.feedforward = variantFrom(ff == "none" ? "extended" : ff);
  const YamlMap trk = ctl.map("pose_tracking");
  run.tracking.k_x_per_s = trk.nonNegative("k_x_per_s", run.tracking.k_x_per_s);
  run.tracking.k_y_per_m2 = trk.nonNegative("k_y_per_m2", run.tracking.k_y_per_m2);
  run.tracking.k_theta_per_m = trk.nonNegative("k_theta_per_m", run.tracking.k_theta_per_m);
  run.tracking.deadband_m = trk.nonNegative("deadband_m", run.tracking.deadband_m);
  run.tracking.deadband_rad = trk.nonNegative("deadband_rad", run.tracking.deadband_rad);
  trk.finish();
  ctl.finish();

  const YamlMap phy = y.map("physics");
  const std::string law = phy.choice("contact_law", {"circle", "ellipse", "pyramid"}, "circle");
  run.physics.contact_law = law == "circle" ? ContactLaw::Circle : law == "ellipse" ? ContactLaw::Ellipse : ContactLaw::Pyramid;
  run.physics.longitudinal_friction_ratio = phy.positive("longitudinal_friction_ratio", run.physics.longitudinal_friction_ratio);
  if (run.physics.contact_law != ContactLaw::Ellipse && run.physics.longitudinal_friction_ratio != 1.0)
    throw InputError(phy.at("longitudinal_friction_ratio"), "contact_law: ellipse (the circle and the pyramid grip alike both ways)");
  run.physics.contact_stiffness_N_per_m = phy.positive("contact_stiffness_N_per_m", run.physics.contact_stiffness_N_per_m);
  run.physics.contact_damping_N_s_per_m = phy.nonNegative("contact_damping_N_s_per_m", run.physics.contact_damping_N_s_per_m);
  run.physics.solver_iterations = static_cast<int>(phy.positive("solver_iterations", run.physics.solver_iterations));
  run.physics.settle_s = phy.nonNegative("settle_s", run.physics.settle_s);
  phy.finish();

  const YamlMap pic = y.map("pictures");
  sc.pictures.width_px = static_cast<int>(pic.positive("width_px", sc.pictures.width_px));
  sc.pictures.height_px = static_cast<int>(pic.positive("height_px", sc.pictures.height_px));
  sc.pictures.extra_times_s = pic.numbers("times_s");
  sc.pictures.chase_distance_m = pic.positive("camera_distance_m", sc.pictures.chase_distance_m);
  sc.pictures.elevation_deg = pic.number("camera_elevation_deg", sc.pictures.elevation_deg);
  sc.pictures.azimuth_deg = pic.number("camera_azimuth_deg", sc.pictures.azimuth_deg);
  sc.pictures.fov_y_deg = pic.positive("fov_deg", sc.pictures.fov_y_deg);
  if (sc.pictures.elevation_deg <= 0 || sc.pictures.elevation_deg >= 90)
    throw InputError(pic.at("camera_elevation_deg"), "an elevation between 0 and 90 degrees");
  if (sc.pictures.fov_y_deg >= 170) throw InputError(pic.at("fov_deg"), "a field of view below 170 degrees");
  for (size_t i = 0; i < sc.pictures.extra_times_s.size(); ++i)
    requireNonNegative(sc.pictures.extra_times_s[i], pic.at("times_s"), "a time in seconds");
  pic.finish();

  const YamlMap sim = y.map("sim");
  run.dt_s = sim.positive("dt_s", 1e-3);
  run.log_interval_s = sim.positive("log_interval_s", 0.01);
  run.analytic.g_m_s2 = sim.positive("gravity_m_s2", 9.81);
  if (run.log_interval_s < run.dt_s) throw InputError(sim.at("log_interval_s"), "a log interval >= dt_s");
  sim.finish();
  y.finish();

  // Everything is read: now the files it points to, then the derived model.
  const TextFile urdf = readText(sc.urdf_path);
  sc.datasheet = loadMotorDatasheet(sc.motor_path);
  sc.motor_derivation = deriveMotor(sc.datasheet);
  run.motor = sc.motor_derivation.params;
  if (sc.datasheet.quoted_torque_constant_Nm_per_A)
    run.paper_torque_constant_Nm_per_A = *sc.datasheet.quoted_torque_constant_Nm_per_A;
  else
    run.paper_torque_constant_Nm_per_A = run.motor.Kt_Nm_per_A();

  run.analytic.mu_v = viscous;
  setRobot(run, buildRobotModel(loadUrdf(urdf.text, urdf.name)));

  try {
    run.profile = buildProfile(sc.route, sc.limits);
  } catch (const RouteError& e) {
    throw InputError(route.at("waypoints_m"), "a route the limits can drive", e.what());
  }
  const Eigen::Vector2d d = sc.route.waypoints_m[1] - sc.route.waypoints_m[0];
  run.start = {sc.route.waypoints_m[0].x(), sc.route.waypoints_m[0].y(), std::atan2(d.y(), d.x())};
  return sc;
}

}  // namespace amr
