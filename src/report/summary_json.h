// summary.json and the parameters JSON (`amrtwin params`), with the names and units the paper's
// equations use.
#pragma once

#include <nlohmann/json.hpp>
#include <vector>

#include "results/run_result.h"
#include "run/scenario_run.h"
#include "scenario/scenario.h"
#include "sizing/inverse_run.h"

namespace amr {

// Input paths are shown relative to `paths_from` (the output folder, absolute) when given, else
// as the scenario was read (as the user typed them): no machine's absolute paths in what is shared.
nlohmann::json paramsJson(const Scenario& sc, const std::string& paths_from = "");
std::string shownPath(const std::string& path, const std::string& paths_from);
nlohmann::json backendJson(const BackendResult& r);
nlohmann::json ledgerJson(const EnergyLedger& L);
nlohmann::json inverseTotalsJson(const InverseTotals& t);
// A backend's warnings and its achieved figures beside the commanded ones (results/run_verdict.h).
nlohmann::json verdictJson(const BackendResult& r);
struct MotorSizing;
nlohmann::json sizingJson(const MotorSizing& s);
// One scenario's summary: its resolved parameters, the motor sizing, the profile, every backend,
// the paper's Simulink-block figure (the inverse of the commanded profile alone), and the verdict
// (every backend's warnings, an undersized motor included).
nlohmann::json summaryJson(const ScenarioRun& run, const std::string& paths_from = "");
nlohmann::json feasibilityJson(const Feasibility& f);

}  // namespace amr
