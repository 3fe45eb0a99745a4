// Runs scenarios on the chosen backends and writes their run folders atomically.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "scenario/scenario.h"
#include "sim/run_result.h"

namespace amr {

struct RunOptions {
  std::vector<Variant> analytic_variants = {Variant::Paper, Variant::Extended};  // empty: none
  bool physics = true;          // open loop: the profile as commanded
  bool physics_tracked = true;  // with the pose tracker closing the loop on the robot's pose
};

struct ScenarioRun {
  const Scenario* scenario;
  std::vector<BackendResult> results;
  nlohmann::json summary;
};

ScenarioRun runScenario(const Scenario& sc, const RunOptions& opt);

class OutputDir;
// The run folder's data. One scenario: summary.json and timeseries.csv. Several: <name>/... for
// each, and summary.json holding them all.
void writeRunData(const std::vector<ScenarioRun>& runs, const OutputDir& out);
// Where one scenario's files go in the run folder ("" or "<name>/").
std::string scenarioFolder(const std::vector<ScenarioRun>& runs, const ScenarioRun& run);

// A plain-text table of the headline figures, for the terminal.
std::string comparisonTable(const std::vector<ScenarioRun>& runs);

}  // namespace amr
