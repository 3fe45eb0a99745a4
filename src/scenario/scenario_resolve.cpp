#include "common/input_limits.h"
#include "control/derived_gains.h"
#include "scenario/robot_inputs.h"
#include "scenario/scenario.h"
#include "trajectory/mission_profile.h"
#include "trajectory/route_plan.h"

namespace amr {

namespace {

// The motor derived from its datasheet, robot.motor_params replacing what they give. The torque
// constant Kt = η·Ke: given with or without η, Ke follows from both.
void resolveMotor(const ScenarioSpec& spec, Scenario& sc) {
  MotorParams& motor = sc.run.motor;
  sc.motor_derivation = deriveMotor(spec.datasheet);
  motor = sc.motor_derivation.params;
  const MotorOverrides& o = spec.motor_params;
  motor.Ra_ohm = o.Ra_ohm.value_or(motor.Ra_ohm);
  motor.friction_torque_Nm = o.friction_torque_Nm.value_or(motor.friction_torque_Nm);
  if (o.torque_constant_Nm_per_A || o.gear_efficiency) {
    const double kt = o.torque_constant_Nm_per_A.value_or(motor.Kt_Nm_per_A());
    motor.efficiency = o.gear_efficiency.value_or(motor.efficiency);
    motor.Ke_V_s_per_rad = kt / motor.efficiency;
  }
  requireInRange(motor.efficiency,
                 {spec.motor_path, 0,
                  "gearbox efficiency Kt/Ke from stall_torque, stall_current_A, no_load_speed_rpm"},
                 limits::kGearboxEfficiency);
  sc.run.paper_torque_constant_Nm_per_A =
      spec.datasheet.quoted_torque_constant_Nm_per_A.value_or(motor.Kt_Nm_per_A());
}

// The driver's voltage bound: the scenario's, or the motor's rated voltage (with a battery model
// too, which the scenario cannot give a supply_V).
void resolveSupply(const ScenarioSpec& spec, Scenario& sc) {
  if (spec.given.supply_V) return;
  sc.run.driver.supply_V =
      requireInRange(spec.datasheet.nominal_voltage_V, {spec.motor_path, 0, "nominal_voltage_V"},
                     limits::kSupply_V);
  sc.derived_defaults.push_back("driver.supply_V: the motor's nominal_voltage_V");
}

// Gains the scenario does not give, by the rule of control/derived_gains.h, within the gains'
// ranges.
void deriveAbsentGains(const ScenarioSpec& spec, Scenario& sc) {
  if (spec.given.Kp && spec.given.Ki) return;
  RunConfig& run = sc.run;
  const AnalyticParams a = lumpedAnalytic(run, run.variant);
  const double J = motorLoopInertia_kgm2(a, run.drive);
  const InputLocation where{spec.motor_path, 0, "controller gains derived from this motor"};
  if (!spec.given.Kp) {
    run.gains.Kp_V_per_rad_s = requireInRange(
        derivedGains(run.motor, J, slippingLoopInertia_kgm2(a, run.drive), run.dt_s).Kp_V_per_rad_s,
        where, limits::kSpeedGain_V_per_rad_s);
    sc.derived_defaults.push_back(
        "controller.Kp_V_per_rad_s = n*Ke, within a 6 dB gain margin on a slipping wheel");
  }
  if (!spec.given.Ki) {
    run.gains.Ki_V_per_rad =
        requireInRange(run.gains.Kp_V_per_rad_s / mechanicalTimeConstant_s(run.motor, J), where,
                       limits::kIntegralGain_V_per_rad);
    sc.derived_defaults.push_back("controller.Ki_V_per_rad = Kp/tau_m, tau_m = J*Ra/(Kt*Ke)");
  }
}

// The profile the route and the limits give, and the start pose on its first waypoint; planned
// for the robot's sideways motion (trajectory/route_plan.h) where the robot pivots off its base
// frame or the scenario asks, a single run only (a mission's way back is buildProfile's).
void resolveMotion(const ScenarioSpec& spec, Scenario& sc) {
  const Route& route = sc.route;
  const bool asked = route.allow_for_slide || route.reference_point == ReferencePoint::Pivot;
  if (asked && sc.run.mission.enabled)
    throw InputError(spec.at.route_plan,
                     "route.allow_for_slide false and route.reference_point base_frame with a "
                     "mission (its way back is not planned for the robot's sideways motion)",
                     "a mission section");
  sc.run.start = {route.waypoints_m[0].x(), route.waypoints_m[0].y(), startHeading(route)};
  try {
    const AnalyticParams extended = lumpedAnalytic(sc.run, Variant::Extended);
    if (!sc.run.mission.enabled && needsPlan(route, extended)) {
      PlannedRoute plan = planRoute(route, sc.limits, extended, sc.run.dt_s);
      sc.run.profile = std::move(plan.profile);
      sc.run.start = plan.start;
    } else {
      sc.run.profile = drivenProfile(route, sc.limits, sc.run.mission.enabled);
    }
  } catch (const RouteError& e) {
    const bool located = e.waypoint >= 0 && e.waypoint < int(spec.at.waypoint_at.size());
    throw InputError(located ? spec.at.waypoint_at[e.waypoint] : spec.at.route,
                     spec.at.route_expected, e.what());
  }
}

}  // namespace

Scenario resolve(const ScenarioSpec& spec) {
  Scenario sc;
  static_cast<ScenarioSpec&>(sc) = spec;
  sc.run = spec.given_run;
  resolveMotor(spec, sc);
  resolveSupply(spec, sc);
  try {
    RobotModel model =
        buildRobotModel(adjustedDescription(spec.urdf_description, spec.robot_adjustments));
    applyRobotContact(model, spec.given, sc.run.physics);
    sc.run.robot = std::move(model);
  } catch (const InputError& e) {
    throw withUrdfLine(e, spec.urdf.text);
  }
  deriveAbsentGains(spec, sc);
  resolveMotion(spec, sc);
  checkRun(sc.run, spec.at.run, spec.options.allow_large);
  return sc;
}

ScenarioSpec caseSpec(const Scenario& base) {
  ScenarioSpec spec = base;
  spec.given_run.gains = base.run.gains;
  spec.given.Kp = spec.given.Ki = true;
  return spec;
}

}  // namespace amr
