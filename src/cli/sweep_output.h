// What `amrtwin sweep` and `amrtwin merge-sweeps` both write: sweep.csv, sweep.json (the optimum
// of each backend, and whether it stands out of the models' disagreement), the charts.
#pragma once

#include <string>

#include "output/output_target.h"
#include "sweep/sweep_table.h"

namespace amr::cli {

// Writes `t` into the folder `target`, committed whole; `manifest`: a shard's shard.json, or
// empty for a whole sweep.
void writeSweepOutputs(const SweepTable& t, const OutputTarget& target,
                       const std::string& manifest = "");

// The shard.json beside a shard's sweep.csv.
std::string manifestPathOf(const std::string& csv);

}  // namespace amr::cli
