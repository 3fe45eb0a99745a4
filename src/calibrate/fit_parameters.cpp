#include "calibrate/fit_parameters.h"

#include <algorithm>
#include <stdexcept>

namespace amr {

namespace {

struct FitRow {
  const char* name;  // the registry entry
  double typical;    // [the entry's unit]
  unsigned needs;
  const char* why;
  bool mirrored = false;
};

const FitRow kRows[] = {
    {"physics.longitudinal_friction_ratio", 1.0, kMotion,
     "mu_long/mu_lat of the ellipse law: the effective track 2(b^2 + a^2/ratio^2)/b, so the yaw "
     "rate the wheel speeds give"},
    {"robot.wheel_radius_scale", 1.0, kMotion,
     "the rolling radius: speed and yaw rate per wheel speed"},
    {"floor.lateral_friction", 1.0, kCurrents,
     "the friction magnitude: the torque a turn takes; the motion a replay of the wheel speeds "
     "gives does not depend on it"},
    {"floor.rolling_friction_m", 1e-3, kCurrents, "rolling resistance: torque at every speed"},
    {"floor.slip_velocity_m_s", 0.05, kMotion,
     "the slip law's scale: the turn's moment grows with the slip speed; with unequal loads the "
     "effective track and pivot move with the turn rate (docs/contact_law.md)"},
    {"robot.com_offset_x_m", 0.05, kMotion,
     "the CoM ahead of the URDF's: the axle loads, so where the robot pivots and the effective "
     "track the wheel speeds turn it with (analytic/skid_solution.h)"},
    {"robot.com_offset_y_m", 0.05, kMotion,
     "the CoM to the left of the URDF's: the side loads, so the pivot's sideways shift", true},
    {"robot.payload_kg", 10.0, kCurrents, "mass and inertia: the torque to accelerate and to turn"},
    {"robot.motor_params.gear_efficiency", 0.7, kCurrents,
     "the torque per ampere (Kt held: Ke = Kt/eta)"},
    {"robot.motor_params.winding_resistance_ohm", 1.0, kCurrents | kVoltages,
     "the voltage a current takes; the speed loop hides it from the currents"},
    {"robot.motor_params.torque_constant_Nm_per_A", 0.3, kCurrents, "the current a torque takes"},
    {"robot.motor_params.friction_torque_Nm", 0.1, kCurrents, "the no-load current"},
    {"battery.R0_ohm", 0.05, kBattery, "the terminal voltage's drop under current"},
    {"battery.capacity_Ah", 10.0, kBattery,
     "the state of charge a charge drawn leaves, so the open-circuit voltage"},
};

std::vector<FitParameter> build() {
  std::vector<FitParameter> out;
  for (const FitRow& r : kRows) {
    const ParamEntry& e = registeredParam(r.name);
    if (!e.fittable || !e.assign || !e.value || !e.range)
      throw std::logic_error(std::string("calibrate: '") + r.name +
                             "' is not a fittable number of the parameter registry");
    out.push_back({&e, r.typical, r.needs, r.why, r.mirrored});
  }
  for (const ParamEntry& e : paramRegistry())
    if (e.fittable &&
        std::none_of(out.begin(), out.end(), [&](const FitParameter& p) { return p.entry == &e; }))
      throw std::logic_error("calibrate: the registry's fittable '" + e.name +
                             "' has no row in calibrate/fit_parameters.cpp");
  return out;
}

bool any(const std::vector<double>& v) { return !v.empty(); }

}  // namespace

const std::vector<FitParameter>& fitParameters() {
  static const std::vector<FitParameter> table = build();
  return table;
}

const FitParameter& fitParameter(const std::string& name, const InputLocation& where) {
  std::string names;
  for (const FitParameter& p : fitParameters()) {
    if (p.name() == name) return p;
    names += (names.empty() ? "" : ", ") + p.name();
  }
  throw InputError(where, "a fittable parameter: " + names, "'" + name + "'");
}

unsigned logEvidence(const DriveLog& log) {
  if (log.segments.empty()) return 0;
  const LogSegment& s = log.segments.front();
  unsigned e = 0;
  if (any(s.x_m) || any(s.yaw_rad) || any(s.vx_m_s) || any(s.yaw_rate_rad_s)) e |= kMotion;
  if (any(s.current_left_A) && any(s.current_right_A)) e |= kCurrents;
  if (any(s.voltage_left_V) && any(s.voltage_right_V)) e |= kVoltages;
  if (any(s.battery_V) && (any(s.battery_A) || (e & kCurrents))) e |= kBattery;
  return e;
}

std::string missingEvidence(unsigned needs, unsigned have) {
  const std::pair<unsigned, const char*> names[] = {{kMotion, "a pose or body velocity"},
                                                    {kCurrents, "motor currents"},
                                                    {kVoltages, "motor voltages"},
                                                    {kBattery, "battery voltage and current"}};
  std::string out;
  for (const auto& [bit, what] : names)
    if ((needs & bit) && !(have & bit)) out += (out.empty() ? "" : ", ") + std::string(what);
  return out;
}

double scenarioValue(const Scenario& sc, const FitParameter& p) { return p.entry->value(sc); }

std::string notApplicable(const Scenario& sc, const FitParameter& p) {
  const ParamEntry& e = *p.entry;
  if (e.requirement && !e.requirement(sc)) return e.requires_field + ": " + e.requires_what;
  return "";
}

RunConfig trialConfig(const Scenario& sc, const std::vector<const FitParameter*>& params,
                      const std::vector<double>& values) {
  // The trial's values in the scenario's spec, resolved again as the loader resolves it.
  ScenarioSpec t = caseSpec(sc);
  for (size_t i = 0; i < params.size(); ++i) params[i]->entry->assign(t, values[i]);
  return resolve(t).run;
}

}  // namespace amr
