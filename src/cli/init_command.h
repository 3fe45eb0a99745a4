// `amrtwin init --urdf FILE [--motor FILE] --out scenario.yaml`: a commented scenario for a robot
// description, ready for `amrtwin run`: the paper's 1 m square, the package folders the URDF's
// package:// paths resolved to, and a motor sized for the robot (the given one, or the first of
// the bundled urdf/motors/ that passes motor sizing, weakest first).
#pragma once

#include "cli/command.h"

namespace amr::cli {

// Registers `amrtwin init` on `app`; the Command runs it.
Command addInitCommand(CLI::App& app);

}  // namespace amr::cli
