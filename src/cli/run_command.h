// `amrtwin run` (also with no subcommand): scenarios on the chosen backends, compared, judged and
// written into one run folder (summary.json, timeseries.csv, charts, snapshots, videos, report).
#pragma once

#include "cli/command.h"

namespace amr::cli {

// Registers `amrtwin run` on `app`; the Command runs it.
Command addRunCommand(CLI::App& app);

}  // namespace amr::cli
