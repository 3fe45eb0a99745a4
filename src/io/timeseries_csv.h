// timeseries.csv: the decimated log of every backend, side by side on one time axis.
#pragma once

#include <string>
#include <vector>

#include "sim/run_result.h"

namespace amr {

std::string timeseriesCsv(const std::vector<BackendResult>& results);

}  // namespace amr
