// summary.json and the parameters JSON (`amrtwin params`), with the names and units the paper's
// equations use.
#pragma once

#include <nlohmann/json.hpp>
#include <vector>

#include "scenario/scenario.h"
#include "sim/inverse_run.h"
#include "sim/run_result.h"

namespace amr {

nlohmann::json paramsJson(const Scenario& sc);
nlohmann::json backendJson(const BackendResult& r);
nlohmann::json ledgerJson(const EnergyLedger& L);
nlohmann::json inverseTotalsJson(const InverseTotals& t);
// One scenario's summary: its resolved parameters, the profile, every backend, and the paper's
// Simulink-block figure (the inverse of the commanded profile alone).
nlohmann::json summaryJson(const Scenario& sc, const std::vector<BackendResult>& results,
                           const InverseTotals& paper_block);

}  // namespace amr
