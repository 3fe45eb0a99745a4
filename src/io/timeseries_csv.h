// timeseries.csv: the decimated log of every backend, side by side on one time axis.
#pragma once

#include <ostream>
#include <vector>

#include "results/run_result.h"

namespace amr {

// Written line by line: the file is never held whole.
void writeTimeseriesCsv(std::ostream& out, const std::vector<BackendResult>& results);

}  // namespace amr
