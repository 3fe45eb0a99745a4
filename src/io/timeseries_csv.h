// timeseries.csv: the decimated log of every backend, side by side on one time axis, each backend's
// columns named "<backend>.<name>" with the drive log's names and wheel order (io/drive_log.h).
#pragma once

#include <ostream>
#include <vector>

#include "results/run_result.h"

namespace amr {

// Written line by line: the file is never held whole.
void writeTimeseriesCsv(std::ostream& out, const std::vector<BackendResult>& results);

}  // namespace amr
