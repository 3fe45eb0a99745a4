// `amrtwin replay`: a measured drive log replayed on a scenario's robot, on the analytic model and
// in physics, against the log and ideal differential drive.
#pragma once

#include "cli/command.h"

namespace amr::cli {

// Registers `amrtwin replay` on `app`; the Command runs it.
Command addReplayCommand(CLI::App& app);

}  // namespace amr::cli
