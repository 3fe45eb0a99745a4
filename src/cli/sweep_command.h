// `amrtwin sweep`: a scenario run over one or two parameters of the registry, in parallel
// threads or as one shard of a job array (merged by `amrtwin merge-sweeps`).
#pragma once

#include "cli/command.h"

namespace amr::cli {

// Registers `amrtwin sweep` on `app`; the Command runs it.
Command addSweepCommand(CLI::App& app);

}  // namespace amr::cli
