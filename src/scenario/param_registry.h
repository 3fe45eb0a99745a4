// The parameter registry: every quantity a user sets in a scenario, once, by its one name (the
// YAML path, e.g. `floor.lateral_friction`), with its unit, its default (read from the struct
// field that holds it: the single source), its range (the bound in common/input_limits.h, by
// reference), its choices, and what may address it: a sweep's --param (by name or a listed alias),
// a calibration fit, a command-line flag. The scenario loader reads every key through it
// (scenario/param_read.h), a sweep case applies its values through it, `amrtwin params --list`
// prints it and docs/scenarios.md's table is generated from it.
#pragma once

#include <string>
#include <vector>

#include "common/input_error.h"

namespace amr {

struct Scenario;
struct ScenarioSpec;

enum class ParamKind {
  Number,   // a real number in `unit`
  Integer,  // a whole number (an iteration count, a pixel count)
  Choice,   // one of `choices`
  Flag,     // true | false
  Text,     // a name, a file path
  List,     // a sequence ([x, y] points, times, names) or a mapping of names
};

struct ParamEntry {
  std::string name;  // the YAML path: section.key (section.sub.key)
  ParamKind kind = ParamKind::Number;
  std::string unit;              // as the YAML gives it ("" for a pure number, "%", "deg")
  const Range* range = nullptr;  // numbers: the bound, in the YAML's unit (common/input_limits.h)
  std::vector<std::string> choices;  // Choice: the names it takes
  std::string what;                  // one line: what it sets
  // Absent from the scenario: "" takes the struct field's default (value(Scenario{})); else how
  // the value is found instead ("required", "the motor's nominal_voltage_V", ...).
  std::string absent;
  // Given the struct field's default: the source that replaces it when present ("the URDF's
  // <contact>").
  std::string except;
  // Numbers: the value a scenario holds, in the YAML's unit (nullptr for Text, List).
  double (*value)(const Scenario&) = nullptr;
  // Choice, Flag: the name a scenario holds.
  std::string (*text)(const Scenario&) = nullptr;
  // Sweepable or fittable: sets the value (in the YAML's unit, checked against `range` first by
  // the caller) in a scenario's spec, which resolve() then derives the rest from
  // (scenario/scenario.h); nullptr for the rest.
  void (*assign)(ScenarioSpec&, double) = nullptr;
  // A sweep or fit needs the scenario to have this: `requires_field` names the scenario key that
  // provides it and `requires_what` what it must be; `requirement(sc)` false refuses the value.
  bool (*requirement)(const ScenarioSpec&) = nullptr;
  std::string requires_field, requires_what;
  std::vector<std::string> aliases;  // other names --param accepts (today's short names)
  bool sweepable = false;            // amrtwin sweep --param
  bool fittable = false;             // calibration (a fit to a robot's log)
  std::string cli_flag;              // the `amrtwin run` flag that overrides it ("" none)
};

// The table, in the order a scenario file's sections come.
const std::vector<ParamEntry>& paramRegistry();
// The entry of a name or an alias; nullptr if none.
const ParamEntry* findParam(const std::string& name_or_alias);
// The entry of a name the code reads: an unregistered one is a programming error
// (std::logic_error), so no key can be read that the registry does not list.
const ParamEntry& registeredParam(const std::string& name);
// The range a registered number key has (std::logic_error if it has none).
const Range& paramRange(const std::string& name);

// An entry's default as the table shows it: the struct field's value, the choice, or `absent`.
std::string paramDefault(const ParamEntry& e);
// "[min, max]" or "(min, max]" in the entry's unit, "" for none.
std::string paramRangeText(const ParamEntry& e);

// The table for a terminal (`amrtwin params --list`), as JSON (`--json`), and as
// docs/scenarios.md's markdown table (`--markdown`, between the markers in docs/scenarios.md).
std::string paramTableText();
std::string paramTableJson();
std::string paramTableMarkdown();

}  // namespace amr
