// `amrtwin motor [DATASHEET]`: a motor's parameters derived from its datasheet, and the
// datasheet's figures checked against them.
#pragma once

#include "cli/command.h"

namespace amr::cli {

// Registers `amrtwin motor` on `app`; the Command runs it.
Command addMotorCommand(CLI::App& app);

}  // namespace amr::cli
