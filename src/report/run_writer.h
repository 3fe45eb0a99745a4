// Writes the data of run scenarios (run/run_scenario.h) into a run folder, and the terminal's
// table.
#pragma once

#include <string>
#include <vector>

#include "run/scenario_run.h"

namespace amr {

class OutputDir;
// The run folder's data. One scenario: summary.json and timeseries.csv. Several: <name>/... for
// each, and summary.json holding them all.
void writeRunData(const std::vector<ScenarioRun>& runs, const OutputDir& out);
// Where one scenario's files go in the run folder ("" or "<name>/"), of `scenarios` or of `runs`.
std::string scenarioFolder(size_t scenarios, const ScenarioRun& run);
std::string scenarioFolder(const std::vector<ScenarioRun>& runs, const ScenarioRun& run);

// The answer (report/run_answer.h), then a plain-text table of the headline figures, for the
// terminal.
std::string comparisonTable(const std::vector<ScenarioRun>& runs);
// A shift's answer in one line (missions per charge, hours to empty, Wh per mission, a mission's
// time) from the backend to trust (contact physics, else the extended model); "" without a
// battery and missions. One of the answer's lines (report/run_answer.h).
std::string shiftHeadline(const ScenarioRun& run);

}  // namespace amr
