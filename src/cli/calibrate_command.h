// `amrtwin calibrate`: a scenario's parameters fitted to measured drive logs (src/calibrate/), the
// result checked with a physics replay and on held-out segments; calibration.json and
// calibrated.yaml.
#pragma once

#include "cli/command.h"

namespace amr::cli {

// Registers `amrtwin calibrate` on `app`; the Command runs it.
Command addCalibrateCommand(CLI::App& app);

}  // namespace amr::cli
