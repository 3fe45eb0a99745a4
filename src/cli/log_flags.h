// The drive-log flags `replay` and `calibrate` share (--columns, --column-scale, --skip-bad-rows)
// and the reader's options they give for a scenario's robot.
#pragma once

#include <CLI/CLI.hpp>
#include <string>

#include "config/run_config.h"
#include "io/drive_log.h"

namespace amr::cli {

struct LogFlags {
  std::string columns, column_scale;
  bool skip_bad_rows = false;
};

void addLogFlags(CLI::App* command, LogFlags& flags);

// The reader's options: the flags' mapping and factors (InputError naming the flag when they
// are not NAME=VALUE pairs, or a factor not a number), progress on, and the robot's wheel radius,
// track and stall current (supply / winding resistance) from `cfg`.
LogReadOptions logReadOptions(const LogFlags& flags, const RunConfig& cfg);

}  // namespace amr::cli
