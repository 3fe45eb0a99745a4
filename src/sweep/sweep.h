// Sweeps over one or two design parameters: every case is a full run (analytic variants and
// contact physics), cases run in parallel on all cores, and a sweep can be cut into shards for a
// cluster's job array and merged back.
#pragma once

#include <cstdio>
#include <functional>
#include <string>
#include <vector>

#include "results/run_result.h"
#include "scenario/param_registry.h"
#include "scenario/scenario.h"

namespace amr {

// An axis: a sweepable entry of the parameter registry (scenario/param_registry.h) and its
// values, in the entry's unit; a choice's (battery.preset) as indices into its choices.
struct SweepAxis {
  const ParamEntry* param;
  std::vector<double> values;
};
// The sweepable entry of a registry name or alias ("limits.v_max_m_s", "cruise_speed"); throws
// std::invalid_argument naming every sweepable one.
const ParamEntry* sweepParam(const std::string& name);
std::vector<double> parseValues(const std::string& spec);  // "a:b:n" (n values) or "a,b,c"
// An axis's --values: numbers as parseValues reads them, or for a choice (battery.preset) its
// names ("lifepo4_4s2p_a123,agm_12v5ah_np"), each held as its index; throws
// std::invalid_argument naming the choices for any other name.
std::vector<double> parseAxisValues(const ParamEntry& p, const std::string& spec);
// A value as the sweep's CSV shows it: a choice's name, else the number.
std::string axisValueText(const ParamEntry& p, double x);
// A choice's index in p.choices; throws std::invalid_argument naming them all.
double choiceIndex(const ParamEntry& p, const std::string& name);

struct SweepCase {
  int index = 0;
  std::vector<double> values;  // one per axis
};

struct SweepRow {
  SweepCase c;
  std::vector<BackendResult> results;  // without logs
  double path_length_m = 0;
};

// The grid (first axis slowest), and the cases of shard k (1-based) of n.
std::vector<SweepCase> sweepCases(const std::vector<SweepAxis>& axes);
std::vector<SweepCase> shardOf(const std::vector<SweepCase>& all, int k, int n);

// The scenario with a case's values set in its spec through their registry entries (each checked
// against its range and requirement) and resolved again (scenario/scenario.h: caseSpec, resolve).
// Throws InputError for a value the scenario cannot take (a corner radius on a sharp route, ...).
Scenario applyCase(const Scenario& base, const std::vector<SweepAxis>& axes, const SweepCase& c);

struct SweepBackends {
  bool analytic = true, physics = true;
};

struct SweepLayout {
  std::vector<std::string> backends;  // the results' backend names, in their order
  bool battery = false;               // the battery columns
};
// The columns of a sweep's table whatever cases a shard holds: the backends each case runs and
// whether the cases carry a battery (from the first of all the cases).
SweepLayout sweepLayout(const Scenario& base, const std::vector<SweepAxis>& axes,
                        const std::vector<SweepCase>& all_cases, const SweepBackends& b);

// Runs the cases on `jobs` threads, the longest routes first; the rows are in the order of `cases`.
// `progress` (nullable) is called after each case finishes.
std::vector<SweepRow> runSweep(
    const Scenario& base, const std::vector<SweepAxis>& axes, const std::vector<SweepCase>& cases,
    const SweepBackends& backends, int jobs,
    const std::function<void(int done, int total, const SweepRow&)>& progress);

}  // namespace amr
