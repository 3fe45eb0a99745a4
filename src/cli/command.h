// One subcommand of amrtwin: each lives in its own file (cli/NAME_command.*), which registers it
// on the app with its flags (`addNAMECommand`) and runs it once parsed. main.cpp lists the
// registrations once and runs the one given (`run` when none is).
#pragma once

#include <CLI/CLI.hpp>
#include <string>

namespace amr::cli {

struct Command {
  CLI::App* app;  // the subcommand, true when it was given
  // Runs it with the flags parsed; `command_line` is recorded in the output's marker. Returns
  // the exit status; throws for the errors main reports.
  int (*run)(const std::string& command_line);
};

// run, sweep, characterize and replay take it; the bounds are in common/input_limits.h (inverse
// streams its profile CSV: no bound).
constexpr const char* kAllowLargeHelp = "accept runs above the work bounds (steps, log rows) x1000";

}  // namespace amr::cli
