// The answer to a run's question, in a few sentences, before any table: which way of driving each
// route costs least (from the backend to trust), whether the two independent models agree, and
// whether every backend drove as asked. At the top of the terminal's output and of report.html.
#pragma once

#include <string>
#include <vector>

#include "run/scenario_run.h"

namespace amr {

// Contact physics and the extended model agree on a scenario when their charges differ by no
// more than this: the 1-% agreement measured on the paper's experiments (docs/experiments.md)
// leaves room for a robot whose CoM is off its axle midline (the models' axle loads agree within
// 3 %, tests/physics/test_engine_vs_model.cpp's kAxleLoads), and 5 % is the agreement issue 31
// asks of third-party robots. Beyond it the summary's figures are said to part.
constexpr double kModelsAgreeCharge = 0.05;

// The backend whose figures answer: open-loop contact physics when it ran, else the extended
// model, else the first that ran (nullptr for a run without results).
const BackendResult* trustedResult(const ScenarioRun& run);

struct RunAnswer {
  // One sentence each: a route's strategies compared (scenarios with the same waypoints), or one
  // scenario's cost; a shift's missions per charge; the models' agreement; the verdicts.
  std::vector<std::string> lines;
};

RunAnswer runAnswer(const std::vector<const ScenarioRun*>& runs);

}  // namespace amr
