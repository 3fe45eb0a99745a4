// `amrtwin merge-sweeps`: the sweep.csv of a sweep's shards (each with its shard.json) checked to
// be the parts of one sweep and merged into one result.
#pragma once

#include "cli/command.h"

namespace amr::cli {

// Registers `amrtwin merge-sweeps` on `app`; the Command runs it.
Command addMergeSweepsCommand(CLI::App& app);

}  // namespace amr::cli
