// Writes a whole run folder: data (summary.json, timeseries.csv), pictures (snapshots, charts)
// and report.html. It appears whole or not at all (OutputDir).
#pragma once

#include <string>
#include <vector>

#include "io/run_writer.h"
#include "report/picture_options.h"

namespace amr {

// Progress lines go to `progress` (null: silent).
void writeRunFolder(const std::vector<ScenarioRun>& runs, const std::string& out_dir,
                    const PictureOptions& pictures, std::FILE* progress);

}  // namespace amr
