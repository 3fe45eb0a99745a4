// `amrtwin characterize`: the skidpad (run/skidpad.h) on a scenario's robot, its tables, charts
// and a ROS 2 diff_drive_controller parameter block.
#pragma once

#include "cli/command.h"

namespace amr::cli {

// The in-place circle was not usable (not steady or saturated): the results are written, flagged,
// without a wheel_separation_multiplier.
constexpr int kExitInvalidMeasurement = 3;

// Registers `amrtwin characterize` on `app`; the Command runs it.
Command addCharacterizeCommand(CLI::App& app);

}  // namespace amr::cli
