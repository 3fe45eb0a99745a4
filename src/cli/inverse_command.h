// `amrtwin inverse PROFILE.csv`: the paper's inverse block (eqs 16-21) on a profile CSV, streamed
// row by row: the wheel torques, currents and voltages it needs, and their totals.
#pragma once

#include "cli/command.h"

namespace amr::cli {

// Registers `amrtwin inverse` on `app`; the Command runs it.
Command addInverseCommand(CLI::App& app);

}  // namespace amr::cli
