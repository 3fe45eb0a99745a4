// The quantities a calibration can fit: each is a fittable entry of the parameter registry
// (scenario/param_registry.h), which gives its name (the scenario key, so a fitted value can be
// written back into a scenario, calibrated.yaml), its unit, its range, what the scenario must have
// for it and how a value is set with everything derived from it. What a fit adds is kept here,
// keyed by the registry name: the size that scales its search and what a log must measure for it
// to change the replay at all. A trial sets its values in a copy of the scenario's spec through
// the registry and resolves it, as the loader does.
#pragma once

#include <string>
#include <vector>

#include "common/input_error.h"
#include "io/drive_log.h"
#include "scenario/param_registry.h"
#include "scenario/scenario.h"

namespace amr {

// What a log must measure (beyond the wheel speeds a replay follows) for a parameter to show in it.
enum Evidence : unsigned {
  kMotion = 1u << 0,    // the pose or the body velocity: the wheels' speeds against the motion
  kCurrents = 1u << 1,  // motor currents: torques (friction, mass, the motor's constants)
  kVoltages = 1u << 2,  // motor voltages (with currents: the winding resistance)
  kBattery = 1u << 3,   // battery voltage (with its current or the motors')
};

struct FitParameter {
  const ParamEntry* entry;  // the registry's: name, unit, range, requirement, assign
  double typical;   // [unit] the search runs in θ/typical: a step of 1 is a change of this size
  unsigned needs;   // Evidence bits, all required
  const char* why;  // what it changes in a replay, and why it needs what it needs
  // The robot at −θ is the mirror image of the robot at θ (a sideways CoM offset): a log of a
  // symmetric robot leaves θ = 0 a stationary point, where a one-sided difference's error
  // (h/2 of the curvature) would be the whole slope. The fit differences it centrally.
  bool mirrored;
  const std::string& name() const { return entry->name; }
  const std::string& unit() const { return entry->unit; }
  const Range& range() const { return *entry->range; }
};

// Every fittable registry entry, in the order calibration.json lists them (std::logic_error if the
// registry marks one fittable that has no row here, or a row names no fittable entry).
const std::vector<FitParameter>& fitParameters();
// The one named, or InputError at `where` listing the names.
const FitParameter& fitParameter(const std::string& name, const InputLocation& where);

// The Evidence a log's segments give (every segment measures the same columns).
unsigned logEvidence(const DriveLog& log);
// "pose or body velocity, motor currents" for the bits of `needs` that `have` lacks.
std::string missingEvidence(unsigned needs, unsigned have);

// A parameter's value in the scenario (the value a fit starts from).
double scenarioValue(const Scenario& sc, const FitParameter& p);
// Why the scenario cannot take a value of p at all ("" when it can): the registry entry's
// requirement (the battery's keys need a battery model, the longitudinal ratio a circle or
// ellipse law).
std::string notApplicable(const Scenario& sc, const FitParameter& p);

// The run configuration with `values[i]` for `params[i]`: set in the scenario's spec through the
// registry entries and resolved again, as a sweep case is (scenario/scenario.h: caseSpec).
RunConfig trialConfig(const Scenario& sc, const std::vector<const FitParameter*>& params,
                      const std::vector<double>& values);

}  // namespace amr
