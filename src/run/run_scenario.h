// One place runs a scenario: every backend the options name, through the one closed loop
// (loop/closed_loop.h), used by the command line, sweeps and the feasibility search.
#pragma once

#include "run/scenario_run.h"

namespace amr {

ScenarioRun runScenario(const Scenario& sc, const RunOptions& opt);

}  // namespace amr
