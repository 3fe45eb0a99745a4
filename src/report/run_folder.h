// Writes a whole run folder: data (summary.json, timeseries.csv), pictures (snapshots, charts)
// and report.html. It appears whole or not at all (OutputDir).
#pragma once

#include <string>
#include <vector>

#include "output/output_target.h"
#include "report/run_writer.h"
#include "scenario/picture_options.h"

namespace amr {

// Each scenario's `pictures` settings apply, with `pictures` from the command line over them.
// Progress lines go to `progress` (null: silent).
void writeRunFolder(const std::vector<ScenarioRun>& runs, const OutputTarget& out_dir,
                    const PictureOverrides& pictures, std::FILE* progress);

}  // namespace amr
