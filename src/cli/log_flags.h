// The arguments `replay` and `calibrate` share: the scenario, the drive logs and their flags
// (--columns, --column-scale, --skip-bad-rows, --allow-large), and the reader's options they give
// for a scenario's robot.
#pragma once

#include <CLI/CLI.hpp>
#include <string>
#include <vector>

#include "config/run_config.h"
#include "io/drive_log.h"
#include "scenario/scenario.h"

namespace amr::cli {

struct LogFlags {
  std::string columns, column_scale;
  bool skip_bad_rows = false;
};

// The positional scenario (`scenario_help`: what the command takes from it) and logs, and the
// flags.
void addLogInputs(CLI::App* command, const char* scenario_help, std::string& scenario,
                  std::vector<std::string>& logs, LogFlags& flags, LoadOptions& load);

// The reader's options: the flags' mapping and factors (InputError naming the flag when they
// are not NAME=VALUE pairs, or a factor not a number), progress on, and the robot's wheel radius,
// track and stall current (supply / winding resistance) from `cfg`.
LogReadOptions logReadOptions(const LogFlags& flags, const RunConfig& cfg);

}  // namespace amr::cli
