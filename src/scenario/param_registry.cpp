#include "scenario/param_registry.h"

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>

#include "battery/battery_limits.h"
#include "common/input_limits.h"
#include "common/units.h"
#include "io/battery_loader.h"
#include "scenario/scenario.h"

namespace amr {

namespace {

using Get = double (*)(const Scenario&);
using Name = std::string (*)(const Scenario&);
using Set = void (*)(ScenarioSpec&, double);
using Has = bool (*)(const ScenarioSpec&);

// An entry under construction: each step returns the entry with one more property.
struct Entry {
  ParamEntry e;
  Entry sweep(std::vector<std::string> aliases, Set assign) const {
    Entry c = *this;
    c.e.sweepable = true;
    c.e.aliases = std::move(aliases);
    c.e.assign = assign;
    return c;
  }
  // A fit sets it through `assign`, or through the sweep's when none is given.
  Entry fit(Set assign = nullptr) const {
    Entry c = *this;
    c.e.fittable = true;
    if (assign) c.e.assign = assign;
    return c;
  }
  Entry needs(Has has, std::string field, std::string what) const {
    Entry c = *this;
    c.e.requirement = has;
    c.e.requires_field = std::move(field);
    c.e.requires_what = std::move(what);
    return c;
  }
  Entry flag(std::string cli) const {
    Entry c = *this;
    c.e.cli_flag = std::move(cli);
    return c;
  }
  Entry unless(std::string absent) const {
    Entry c = *this;
    c.e.absent = std::move(absent);
    return c;
  }
  Entry except(std::string when) const {
    Entry c = *this;
    c.e.except = std::move(when);
    return c;
  }
};

Entry number(std::string name, const Range& r, Get get, std::string what) {
  Entry c;
  c.e.name = std::move(name);
  c.e.unit = r.unit;
  c.e.range = &r;
  c.e.value = get;
  c.e.what = std::move(what);
  return c;
}
Entry integer(std::string name, const Range& r, Get get, std::string what) {
  Entry c = number(std::move(name), r, get, std::move(what));
  c.e.kind = ParamKind::Integer;
  return c;
}
Entry choice(std::string name, std::vector<std::string> choices, Name get, std::string what) {
  Entry c;
  c.e.name = std::move(name);
  c.e.kind = ParamKind::Choice;
  c.e.choices = std::move(choices);
  c.e.text = get;
  c.e.what = std::move(what);
  return c;
}
Entry flagValue(std::string name, Name get, std::string what) {
  Entry c = choice(std::move(name), {"true", "false"}, get, std::move(what));
  c.e.kind = ParamKind::Flag;
  return c;
}
Entry text(std::string name, std::string what, std::string absent) {
  Entry c;
  c.e.name = std::move(name);
  c.e.kind = ParamKind::Text;
  c.e.what = std::move(what);
  c.e.absent = std::move(absent);
  return c;
}
Entry list(std::string name, std::string unit, const Range* r, std::string what,
           std::string absent) {
  Entry c = text(std::move(name), std::move(what), std::move(absent));
  c.e.kind = ParamKind::List;
  c.e.unit = std::move(unit);
  c.e.range = r;
  return c;
}

template <class E>
std::vector<std::string> namesOf(const char* (*name)(E), int count) {
  std::vector<std::string> out;
  for (int i = 0; i < count; ++i) out.emplace_back(name(static_cast<E>(i)));
  return out;
}

std::vector<std::string> batteryChoices() {
  std::vector<std::string> out{"ideal"};
  for (const auto& n : batteryPresetNames()) out.push_back(n);
  return out;
}

// A sweep's battery.preset value is the preset's index in batteryPresetNames(): the pack is
// loaded whole, at the scenario's initial state of charge.
void assignPreset(ScenarioSpec& sc, double index) {
  BatteryParams& battery = sc.given_run.battery.model;
  const auto names = batteryPresetNames();
  const double soc = battery.ideal ? 1.0 : battery.initial_soc;
  sc.battery_path = batteryPresetPath(names[static_cast<size_t>(index)]);
  battery = loadBatteryFile(sc.battery_path);
  battery.initial_soc = soc;
}

std::vector<ParamEntry> build() {
  const std::string kDerivedGain = "derived from the motor and the wheel (control/derived_gains.h)";
  const std::string kFromPreset = "the battery file's";
  const std::string kDatasheet = "from the motor datasheet (amrtwin motor)";
  const std::vector<Entry> t = {
      text("name", "the scenario's name: its folder under --out", "required"),
      // robot
      text("robot.urdf", "the robot's URDF file, relative to the scenario", "required"),
      text("robot.motor", "the motor datasheet (YAML), relative to the scenario", "required"),
      number(
          "robot.viscous_N_s_per_m", limits::kViscous_N_s_per_m,
          [](const Scenario& s) { return s.run.viscous_N_s_per_m; }, "viscous friction μv"),
      choice(
          "robot.drive", namesOf(driveName, 2),
          [](const Scenario& s) -> std::string { return driveName(s.run.drive); },
          "a motor a wheel, or one a side driving both its wheels"),
      number(
          "robot.payload_kg", limits::kPayload_kg,
          [](const Scenario& s) { return s.robot_adjustments.payload_kg; },
          "a load on the root link, spread like its own mass")
          .sweep({"payload"}, [](ScenarioSpec& s, double x) { s.robot_adjustments.payload_kg = x; })
          .fit(),
      number(
          "robot.com_offset_x_m", limits::kComOffset_m,
          [](const Scenario& s) { return s.robot_adjustments.com_offset_x_m; },
          "the root link's CoM moved forward of the URDF's")
          .fit([](ScenarioSpec& s, double x) { s.robot_adjustments.com_offset_x_m = x; }),
      number(
          "robot.com_offset_y_m", limits::kComOffset_m,
          [](const Scenario& s) { return s.robot_adjustments.com_offset_y_m; },
          "the root link's CoM moved left of the URDF's")
          .fit([](ScenarioSpec& s, double x) { s.robot_adjustments.com_offset_y_m = x; }),
      number(
          "robot.wheel_radius_scale", limits::kWheelRadiusScale,
          [](const Scenario& s) { return s.robot_adjustments.wheel_radius_scale; },
          "every wheel's collision radius times this (the rolling radius)")
          .fit([](ScenarioSpec& s, double x) { s.robot_adjustments.wheel_radius_scale = x; }),
      // robot.motor_params: replacing what the motor datasheet's derivation gives
      number(
          "robot.motor_params.winding_resistance_ohm", limits::kArmatureResistance_ohm,
          [](const Scenario& s) { return s.run.motor.Ra_ohm; }, "armature resistance")
          .fit([](ScenarioSpec& s, double x) { s.motor_params.Ra_ohm = x; })
          .unless(kDatasheet),
      number(
          "robot.motor_params.torque_constant_Nm_per_A", limits::kTorqueConstant_Nm_per_A,
          [](const Scenario& s) { return s.run.motor.Kt_Nm_per_A(); },
          "torque constant at the output shaft (η·Ke; a fit keeps η, sets Ke)")
          .fit([](ScenarioSpec& s, double x) { s.motor_params.torque_constant_Nm_per_A = x; })
          .unless(kDatasheet),
      number(
          "robot.motor_params.gear_efficiency", limits::kGearboxEfficiency,
          [](const Scenario& s) { return s.run.motor.efficiency; },
          "the gearbox's efficiency η (a fit keeps Kt: Ke = Kt/η)")
          .fit([](ScenarioSpec& s, double x) { s.motor_params.gear_efficiency = x; })
          .unless(kDatasheet),
      number(
          "robot.motor_params.friction_torque_Nm", limits::kFrictionTorque_Nm,
          [](const Scenario& s) { return s.run.motor.friction_torque_Nm; },
          "no-load friction at the output shaft (Kt·I0)")
          .fit([](ScenarioSpec& s, double x) { s.motor_params.friction_torque_Nm = x; })
          .unless(kDatasheet),
      list("robot.wheel_joints", "", nullptr, "the wheels' joint names",
           "found by their round collisions"),
      list("robot.package_paths", "", nullptr, "NAME: DIR for package://NAME/... (DIR relative)",
           "--package-path only"),
      // floor
      number(
          "floor.lateral_friction", limits::kFloorFriction,
          [](const Scenario& s) { return s.run.floor.lateral_friction; },
          "the floor's Coulomb coefficient (a factor of each link's pair)")
          .sweep({"floor_friction"},
                 [](ScenarioSpec& s, double x) { s.given_run.floor.lateral_friction = x; })
          .fit(),
      number(
          "floor.rolling_friction_m", limits::kFrictionLength_m,
          [](const Scenario& s) { return s.run.floor.rolling_friction_m; },
          "rolling resistance as a length (μr·R), scaled by the link's μ")
          .fit([](ScenarioSpec& s, double x) { s.given_run.floor.rolling_friction_m = x; }),
      number(
          "floor.slip_velocity_m_s", limits::kSlipVelocity_m_s,
          [](const Scenario& s) { return s.run.floor.slip_velocity_m_s; },
          "the slip speed over which the friction grows to the Coulomb bound (0: Coulomb)")
          .fit([](ScenarioSpec& s, double x) { s.given_run.floor.slip_velocity_m_s = x; }),
      number(
          "floor.grade_percent", limits::kGrade_percent,
          [](const Scenario& s) { return 100 * std::tan(s.run.floor.grade_rad); },
          "the floor's slope"),
      number(
          "floor.grade_heading_deg", limits::kHeading_deg,
          [](const Scenario& s) { return radToDeg(s.run.floor.grade_heading_rad); },
          "the uphill direction about +z from +x"),
      // route
      list("route.waypoints_m", "m", &limits::kCoordinate_m, "[[x, y], ...]",
           "one of waypoints_m, vda5050_order, waypoints_csv"),
      text("route.vda5050_order", "a VDA 5050 2.x order (JSON) with the waypoints",
           "one of waypoints_m, vda5050_order, waypoints_csv"),
      text("route.waypoints_csv", "a CSV x,y[,v_max] with the waypoints",
           "one of waypoints_m, vda5050_order, waypoints_csv"),
      choice(
          "route.strategy", namesOf(strategyName, 2),
          [](const Scenario& s) -> std::string { return strategyName(s.route.strategy); },
          "stop and turn in place at each waypoint, or round the corners"),
      number(
          "route.start_heading_deg", limits::kHeading_deg,
          [](const Scenario& s) { return radToDeg(*s.route.start_heading_rad); },
          "the robot's heading before the route; it turns in place from it")
          .unless("along the first leg (or the first waypoint's heading)"),
      choice(
          "route.reference_point", namesOf(referencePointName, 2),
          [](const Scenario& s) -> std::string {
            return referencePointName(s.route.reference_point);
          },
          "the point that follows the route: the base link's origin, or the point the robot "
          "pivots about turning in place (trajectory/route_plan.h)"),
      flagValue(
          "route.allow_for_slide",
          [](const Scenario& s) -> std::string {
            return s.route.allow_for_slide ? "true" : "false";
          },
          "plan the waypoints inward by the slide the model predicts out of each corner"),
      list("route.action_durations_s", "s", &limits::kActionDuration_s,
           "how long each VDA 5050 actionType takes at rest: {pick: 8, drop: 6}",
           "none: a blocking action takes no time (a note says which)"),
      number(
          "route.corner_radius_m", limits::kCornerRadius_m,
          [](const Scenario& s) { return s.route.corner_radius_m; },
          "the radius of a smooth corner's arc")
          .sweep({"corner_radius"}, [](ScenarioSpec& s, double x) { s.route.corner_radius_m = x; })
          .needs([](const ScenarioSpec& s) { return s.route.strategy == Strategy::Smooth; },
                 "route.strategy", "a smooth route to sweep the corner radius"),
      // limits
      number(
          "limits.v_max_m_s", limits::kSpeed_m_s,
          [](const Scenario& s) { return s.limits.v_max_m_s; }, "the cruise speed")
          .sweep({"cruise_speed", "cruise_speed_m_s"},
                 [](ScenarioSpec& s, double x) { s.limits.v_max_m_s = x; }),
      number(
          "limits.a_max_m_s2", limits::kAcceleration_m_s2,
          [](const Scenario& s) { return s.limits.a_max_m_s2; }, "the acceleration"),
      number(
          "limits.w_max_rad_s", limits::kYawRate_rad_s,
          [](const Scenario& s) { return s.limits.w_max_rad_s; }, "the yaw rate"),
      number(
          "limits.alpha_max_rad_s2", limits::kYawAcceleration_rad_s2,
          [](const Scenario& s) { return s.limits.alpha_max_rad_s2; }, "the yaw acceleration"),
      // driver
      number(
          "driver.supply_V", limits::kSupply_V,
          [](const Scenario& s) { return s.run.driver.supply_V; }, "the H-bridge's supply")
          .unless("the motor's nominal_voltage_V (a battery: its open-circuit voltage)"),
      number(
          "driver.current_limit_A", limits::kCurrentLimit_A,
          [](const Scenario& s) { return s.run.driver.current_limit_A; },
          "the driver's current limit")
          .unless("none"),
      // battery
      choice(
          "battery", batteryChoices(),
          [](const Scenario& s) -> std::string { return s.run.battery.model.name; },
          "the battery: ideal (a fixed bus) or a built-in preset; or the section below"),
      choice("battery.preset", batteryPresetNames(), nullptr, "a built-in battery preset")
          .sweep({"battery_preset"}, assignPreset)
          .unless("one of battery.preset, battery.file; neither: the ideal bus"),
      text("battery.file", "a battery file (as urdf/batteries/), relative to the scenario",
           "one of battery.preset, battery.file; neither: the ideal bus"),
      flagValue(
          "battery.accepts_regeneration",
          [](const Scenario& s) -> std::string {
            return s.run.battery.accepts_regeneration ? "true" : "false";
          },
          "else regenerated power is burnt in the brake resistor"),
      number(
          "battery.capacity_Ah", limits::kCapacity_Ah,
          [](const Scenario& s) { return s.run.battery.model.capacity_Ah; },
          "the pack's capacity, its resistances kept")
          .sweep({"battery_capacity", "battery_capacity_Ah"},
                 [](ScenarioSpec& s, double x) { s.given_run.battery.model.capacity_Ah = x; })
          .fit()
          .needs([](const ScenarioSpec& s) { return !s.given_run.battery.model.ideal; }, "battery",
                 "a battery model (battery: PRESET)")
          .unless(kFromPreset),
      number(
          "battery.initial_soc", limits::kStateOfCharge,
          [](const Scenario& s) { return s.run.battery.model.initial_soc; },
          "the state of charge at the start"),
      number(
          "battery.cutoff_V", limits::kPackVoltage_V,
          [](const Scenario& s) { return s.run.battery.model.cutoff_V; },
          "the BMS's undervoltage cutoff")
          .unless(kFromPreset),
      number(
          "battery.cutoff_delay_s", limits::kCutoffDelay_s,
          [](const Scenario& s) { return s.run.battery.model.cutoff_delay_s; },
          "below the cutoff this long ends the run"),
      number(
          "battery.R0_ohm", limits::kPackResistance_ohm,
          [](const Scenario& s) { return s.run.battery.model.R0_ohm; },
          "the pack's series resistance")
          .fit([](ScenarioSpec& s, double x) { s.given_run.battery.model.R0_ohm = x; })
          .needs([](const ScenarioSpec& s) { return !s.given_run.battery.model.ideal; }, "battery",
                 "a battery model (battery: PRESET)")
          .unless(kFromPreset),
      number(
          "battery.charge_efficiency", limits::kChargeEfficiency,
          [](const Scenario& s) { return s.run.battery.model.charge_efficiency; },
          "of the charge returned, the part stored")
          .unless(kFromPreset),
      // mission
      integer(
          "mission.repeat", limits::kMissionRepeat,
          [](const Scenario& s) { return double(s.run.mission.repeat); },
          "missions to drive (or until_empty)"),
      number(
          "mission.until_soc", limits::kStateOfCharge,
          [](const Scenario& s) { return s.run.mission.until_soc; },
          "repeat until_empty: stop at or below this state of charge"),
      number(
          "mission.dwell_s", limits::kDwell_s,
          [](const Scenario& s) { return s.run.mission.dwell_s; }, "at rest after each mission"),
      number(
          "mission.standby_W", limits::kStandby_W,
          [](const Scenario& s) { return s.run.mission.standby_W; },
          "the electronics, drawn all the time")
          .sweep({"standby", "standby_W"},
                 [](ScenarioSpec& s, double x) { s.given_run.mission.standby_W = x; })
          .needs([](const ScenarioSpec& s) { return s.given_run.mission.enabled; }, "mission",
                 "a mission: section to sweep standby_W"),
      number(
          "mission.max_duration_s", limits::kShift_s,
          [](const Scenario& s) { return s.run.mission.max_duration_s; },
          "repeat until_empty: the run ends here if the battery lasts"),
      // controller
      number(
          "controller.Kp_V_per_rad_s", limits::kSpeedGain_V_per_rad_s,
          [](const Scenario& s) { return s.run.gains.Kp_V_per_rad_s; },
          "the wheel-speed PI's proportional gain")
          .unless(kDerivedGain),
      number(
          "controller.Ki_V_per_rad", limits::kIntegralGain_V_per_rad,
          [](const Scenario& s) { return s.run.gains.Ki_V_per_rad; },
          "the wheel-speed PI's integral gain")
          .unless(kDerivedGain),
      choice(
          "controller.feedforward", {"paper", "extended", "none"},
          [](const Scenario& s) -> std::string {
            return s.run.use_feedforward ? variantName(s.run.feedforward) : "none";
          },
          "the controller's inverse model for the torque feed-forward (none: no torque term; "
          "the back-EMF term Ke*w of the target speed stays, so zero gains still drive)"),
      number(
          "controller.pose_tracking.k_x_per_s", limits::kTrackingGain,
          [](const Scenario& s) { return s.run.tracking.k_x_per_s; },
          "pose tracking: along-track gain [1/s]"),
      number(
          "controller.pose_tracking.k_y_per_m2", limits::kTrackingGain,
          [](const Scenario& s) { return s.run.tracking.k_y_per_m2; },
          "pose tracking: cross-track gain [1/m^2]"),
      number(
          "controller.pose_tracking.k_theta_per_m", limits::kTrackingGain,
          [](const Scenario& s) { return s.run.tracking.k_theta_per_m; },
          "pose tracking: heading gain [1/m]"),
      number(
          "controller.pose_tracking.deadband_m", limits::kDeadband_m,
          [](const Scenario& s) { return s.run.tracking.deadband_m; },
          "pose tracking: position deadband"),
      number(
          "controller.pose_tracking.deadband_rad", limits::kDeadband_rad,
          [](const Scenario& s) { return s.run.tracking.deadband_rad; },
          "pose tracking: heading deadband"),
      // physics
      choice(
          "physics.contact_law", namesOf(contactLawName, 3),
          [](const Scenario& s)
              -> std::string { return contactLawName(s.run.physics.contact_law); },
          "the friction law at each wheel (analytic/contact_law.h)")
          .except("the URDF's gazebo mu1/mu2 (not 1): ellipse"),
      number(
          "physics.longitudinal_friction_ratio", limits::kLongitudinalFrictionRatio,
          [](const Scenario& s) { return s.run.physics.longitudinal_friction_ratio; },
          "ellipse only: μ_long/μ_lat")
          .fit([](ScenarioSpec& s, double x) {
            useEllipse(s.given_run.physics, x);
            s.given.contact_law = true;  // the fit's, not the URDF's μ1/μ2
          })
          .needs(
              [](const ScenarioSpec& s) {
                return s.given_run.physics.contact_law != ContactLaw::Pyramid;
              },
              "physics.contact_law", "circle or ellipse (the pyramid law grips alike both ways)")
          .except("the URDF's gazebo mu1/mu2"),
      number(
          "physics.contact_stiffness_N_per_m", limits::kContactStiffness_N_per_m,
          [](const Scenario& s) { return s.run.physics.contact_stiffness_N_per_m; },
          "soft wheel contact stiffness")
          .except("the URDF's <contact>"),
      number(
          "physics.contact_damping_N_s_per_m", limits::kContactDamping_N_s_per_m,
          [](const Scenario& s) { return s.run.physics.contact_damping_N_s_per_m; },
          "soft wheel contact damping")
          .except("the URDF's <contact>"),
      integer(
          "physics.solver_iterations", limits::kSolverIterations,
          [](const Scenario& s) { return double(s.run.physics.solver_iterations); },
          "contact solver iterations a step, at most"),
      number(
          "physics.settle_s", limits::kSettle_s,
          [](const Scenario& s) { return s.run.physics.settle_s; },
          "at rest before the profile starts"),
      // pictures
      integer(
          "pictures.width_px", limits::kImageSide_px,
          [](const Scenario& s) { return double(s.pictures.width_px); }, "snapshot width")
          .flag("--image-width"),
      integer(
          "pictures.height_px", limits::kImageSide_px,
          [](const Scenario& s) { return double(s.pictures.height_px); }, "snapshot height")
          .flag("--image-height"),
      list("pictures.times_s", "s", &limits::kTime_s, "extra snapshot times", "none")
          .flag("--snapshot-times"),
      number(
          "pictures.camera_distance_m", limits::kCameraDistance_m,
          [](const Scenario& s) { return s.pictures.camera_distance_m.value_or(0); },
          "event views: the camera's distance")
          .flag("--camera-distance")
          .unless("from the robot's size"),
      number(
          "pictures.camera_elevation_deg", limits::kCameraElevation_deg,
          [](const Scenario& s) { return s.pictures.camera_elevation_deg; },
          "the camera's height angle")
          .flag("--camera-elevation"),
      number(
          "pictures.camera_azimuth_deg", limits::kCameraAzimuth_deg,
          [](const Scenario& s) { return s.pictures.camera_azimuth_deg; },
          "the direction it looks from (0: from +x)")
          .flag("--camera-azimuth"),
      number(
          "pictures.fov_deg", limits::kFieldOfView_deg,
          [](const Scenario& s) { return s.pictures.fov_deg; }, "vertical field of view")
          .flag("--fov"),
      flagValue(
          "pictures.video",
          [](const Scenario& s) -> std::string { return s.pictures.video ? "true" : "false"; },
          "a video of the run in the report")
          .flag("--no-video"),
      number(
          "pictures.video_speed", limits::kVideoSpeed,
          [](const Scenario& s) { return s.pictures.video_speed; },
          "seconds of the run a second of video (1: real time)"),
      // sim
      number(
          "sim.dt_s", limits::kTimeStep_s, [](const Scenario& s) { return s.run.dt_s; },
          "the time step"),
      number(
          "sim.log_interval_s", limits::kLogInterval_s,
          [](const Scenario& s) { return s.run.log_interval_s; }, "the log's row spacing"),
      number(
          "sim.gravity_m_s2", limits::kGravity_m_s2,
          [](const Scenario& s) { return s.run.world.gravity_m_s2; }, "gravity"),
  };
  std::vector<ParamEntry> out;
  for (const auto& c : t) out.push_back(c.e);
  return out;
}

const char* kindName(ParamKind k) {
  static const char* const names[] = {"number", "integer", "choice", "flag", "text", "list"};
  return names[static_cast<int>(k)];  // in ParamKind's order
}

std::string joined(const std::vector<std::string>& items, const char* sep) {
  std::string s;
  for (const auto& i : items) s += (s.empty() ? "" : sep) + i;
  return s;
}

}  // namespace

const std::vector<ParamEntry>& paramRegistry() {
  static const std::vector<ParamEntry> table = build();
  return table;
}

const ParamEntry* findParam(const std::string& name) {
  for (const auto& e : paramRegistry()) {
    if (e.name == name) return &e;
    for (const auto& a : e.aliases)
      if (a == name) return &e;
  }
  return nullptr;
}

const ParamEntry& registeredParam(const std::string& name) {
  const ParamEntry* e = findParam(name);
  if (!e || e->name != name)
    throw std::logic_error("scenario key '" + name + "' is not in the parameter registry");
  return *e;
}

const Range& paramRange(const std::string& name) {
  const ParamEntry& e = registeredParam(name);
  if (!e.range) throw std::logic_error("scenario key '" + name + "' has no range");
  return *e.range;
}

std::string paramDefault(const ParamEntry& e) {
  if (!e.absent.empty()) return e.absent;
  static const Scenario defaults;  // every field at its struct default
  const std::string field = e.value  ? showNumber(e.value(defaults))
                            : e.text ? e.text(defaults)
                                     : "";
  return e.except.empty() ? field : field + "; else " + e.except;
}

std::string paramRangeText(const ParamEntry& e) {
  if (e.kind == ParamKind::Choice || e.kind == ParamKind::Flag) return joined(e.choices, " | ");
  if (!e.range) return "";
  return std::string(e.range->min_excluded ? "(" : "[") + showNumber(e.range->min) + ", " +
         showNumber(e.range->max) + "]";
}

namespace {
std::string uses(const ParamEntry& e) {
  std::vector<std::string> u;
  if (e.sweepable) u.push_back("sweep");
  if (e.fittable) u.push_back("fit");
  if (!e.cli_flag.empty()) u.push_back(e.cli_flag);
  return joined(u, ", ");
}
}  // namespace

std::string paramTableText() {
  std::vector<std::vector<std::string>> rows{
      {"name", "unit", "default", "range", "sweep", "fit", "aliases, flag", "what"}};
  for (const auto& e : paramRegistry()) {
    std::vector<std::string> extra = e.aliases;
    if (!e.cli_flag.empty()) extra.push_back(e.cli_flag);
    rows.push_back({e.name, e.unit.empty() ? "-" : e.unit, paramDefault(e), paramRangeText(e),
                    e.sweepable ? "yes" : "no", e.fittable ? "yes" : "no", joined(extra, ", "),
                    e.what});
  }
  std::vector<size_t> width(rows[0].size(), 0);
  for (const auto& r : rows)
    for (size_t c = 0; c < r.size(); ++c) width[c] = std::max(width[c], r[c].size());
  std::ostringstream o;
  for (const auto& r : rows) {
    for (size_t c = 0; c + 1 < r.size(); ++c)
      o << r[c] << std::string(width[c] - r[c].size() + 2, ' ');
    o << r.back() << "\n";
  }
  return o.str();
}

std::string paramTableJson() {
  nlohmann::json a = nlohmann::json::array();
  for (const auto& e : paramRegistry()) {
    nlohmann::json j{{"name", e.name},         {"kind", kindName(e.kind)},
                     {"unit", e.unit},         {"default", paramDefault(e)},
                     {"what", e.what},         {"sweepable", e.sweepable},
                     {"fittable", e.fittable}, {"aliases", e.aliases}};
    if (e.range)
      j["range"] = {{"min", e.range->min},
                    {"max", e.range->max},
                    {"min_excluded", e.range->min_excluded},
                    {"reason", e.range->reason}};
    if (!e.choices.empty()) j["choices"] = e.choices;
    j["cli_flag"] = e.cli_flag.empty() ? nlohmann::json(nullptr) : nlohmann::json(e.cli_flag);
    a.push_back(j);
  }
  return a.dump(2) + "\n";
}

std::string paramTableMarkdown() {
  std::ostringstream o;
  o << "| key | unit | default | range or choices | what | sweep, fit, flag |\n"
    << "| --- | --- | --- | --- | --- | --- |\n";
  auto cell = [](std::string s) {  // a markdown cell: '|' escaped
    for (size_t i = 0; (i = s.find('|', i)) != std::string::npos; i += 2) s.insert(i, "\\");
    return s;
  };
  for (const auto& e : paramRegistry()) {
    std::string u = uses(e);
    if (!e.aliases.empty()) u += " (" + joined(e.aliases, ", ") + ")";
    o << "| `" << e.name << "` | " << cell(e.unit) << " | " << cell(paramDefault(e)) << " | "
      << cell(paramRangeText(e)) << " | " << cell(e.what) << " | " << cell(u) << " |\n";
  }
  return o.str();
}

}  // namespace amr
