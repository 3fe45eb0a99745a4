// The arguments `replay` and `calibrate` share: the scenario, the drive logs and their flags
// (--columns, --column-scale, --skip-bad-rows, --allow-large), and the reader's options they give
// for a scenario's robot.
#pragma once

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "config/run_config.h"
#include "io/drive_log.h"
#include "scenario/scenario.h"

namespace amr::cli {

struct LogFlags {
  std::string columns, column_scale;
  bool skip_bad_rows = false;
  bool keep_repeated_rows = false;
};

// The positional scenario (`scenario_help`: what the command takes from it) and logs, and the
// flags.
void addLogInputs(CLI::App* command, const char* scenario_help, std::string& scenario,
                  std::vector<std::string>& logs, LogFlags& flags, LoadOptions& load);

// The reader's options: the flags' mapping and factors (InputError naming the flag when they
// are not NAME=VALUE pairs, or a factor not a number), progress on, and the robot's wheel radius,
// track and stall current (supply / winding resistance) from `cfg`.
LogReadOptions logReadOptions(const LogFlags& flags, const RunConfig& cfg);

// More than this fraction of the wheel-speed samples beyond the motor's no-load speed is a unit
// error, not a drive: a motor turns its wheel faster than that only when dragged or downhill, and
// for moments, not for most of a log.
constexpr double kUnitErrorFraction = 0.5;

// What the reader found that the user must hear (on the terminal, in the command's JSON and
// report): wheel speeds beyond the motor (with the unit they are likely in and the flag that
// converts it), a motor saturated in most segments. Empty when nothing.
std::string wheelUnitWarning(const DriveLog& log, const LogReadOptions& o);
std::string saturationWarning(long saturated, long segments);
// One line a sensor slower than the log's rows, and what the reader did (DriveLog::repeats).
std::vector<std::string> sensorRateNotes(const DriveLog& log, const LogReadOptions& o);
// The same into a command's JSON: `sensors` (each with its rows, repeats and segments slower than
// the rows), `rows_repeated_dropped`, `wheel_samples_interpolated`.
void addSensorRates(nlohmann::json& j, const DriveLog& log);

}  // namespace amr::cli
