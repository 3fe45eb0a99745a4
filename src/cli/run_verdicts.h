// The command line's side of motor sizing and run verdicts (sizing/motor_sizing.h,
// results/run_verdict.h): an undersized motor refused before the run, and the warnings of a run
// that did not do what was asked printed under the table, with --strict's exit status.
#pragma once

#include <cstdio>
#include <string>
#include <vector>

#include "run/scenario_run.h"
#include "scenario/scenario.h"

namespace amr::cli {

constexpr int kExitRunFailedStrict = 3;  // --strict: a run finished with warnings

// Prints the figures of every scenario whose motor is undersized to `err`; true when the run is
// to be refused (some undersized, not allowed).
bool undersizedRefusal(const std::vector<Scenario>& loaded, bool allow_undersized, std::FILE* err);
// The same for sizing reports made elsewhere (sizingReport: empty when the motor suffices).
bool undersizedRefusal(const std::vector<std::string>& reports, bool allow_undersized,
                       std::FILE* err);

// Prints each note and warning of each run to `out` (under the table); returns the exit status:
// 0, or kExitRunFailedStrict with `strict` and any warning (notes never fail a run).
int reportVerdicts(const std::vector<ScenarioRun>& runs, bool strict, std::FILE* out);

}  // namespace amr::cli
