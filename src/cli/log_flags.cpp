#include "cli/log_flags.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>

#include "cli/command.h"
#include "common/angles.h"
#include "common/input_error.h"
#include "io/csv_format.h"

namespace amr::cli {

namespace {

// "A=B,C=D" into pairs; `flag` names the option in errors.
std::map<std::string, std::string> pairs(const std::string& text, const char* flag) {
  std::map<std::string, std::string> out;
  if (text.empty()) return out;
  for (const std::string& item : splitCsvLine(text)) {
    const auto eq = item.find('=');
    if (eq == std::string::npos || eq == 0 || eq + 1 == item.size())
      throw InputError({"command line", 0, flag}, "NAME=VALUE pairs, comma-separated",
                       "'" + item + "'");
    if (!out.emplace(item.substr(0, eq), item.substr(eq + 1)).second)
      throw InputError({"command line", 0, flag}, "each NAME once", "'" + item + "'");
  }
  return out;
}

}  // namespace

void addLogInputs(CLI::App* r, const char* scenario_help, std::string& scenario,
                  std::vector<std::string>& logs, LogFlags& flags, LoadOptions& load) {
  r->add_option("scenario", scenario, scenario_help)->required();
  r->add_option("logs", logs, "drive-log CSV files (docs/replay.md: the columns)")->required();
  r->add_option("--columns", flags.columns,
                "NAME=HEADER,...: the log's headers for canonical names");
  r->add_option("--column-scale", flags.column_scale,
                "NAME=FACTOR,...: to SI (rpm to rad/s: 0.10471975512)");
  r->add_flag("--skip-bad-rows", flags.skip_bad_rows,
              "skip and count bad rows instead of refusing");
  r->add_flag("--keep-repeated-rows", flags.keep_repeated_rows,
              "keep rows that repeat a slower sensor's values (docs/calibration.md: Sensors "
              "slower than the log)");
  r->add_flag("--allow-large", load.allow_large, kAllowLargeHelp);
}

LogReadOptions logReadOptions(const LogFlags& a, const RunConfig& cfg) {
  LogReadOptions o;
  o.columns = pairs(a.columns, "--columns");
  for (const auto& [name, factor] : pairs(a.column_scale, "--column-scale")) {
    if (!isDecimalNumber(factor))
      throw InputError({"command line", 0, "--column-scale"}, "a number for " + name,
                       "'" + factor + "'");
    o.scale[name] = std::strtod(factor.c_str(), nullptr);
  }
  o.skip_bad_rows = a.skip_bad_rows;
  o.show_progress = true;
  o.wheel_radius_m = cfg.robot.wheel_radius_m;
  o.track_m = cfg.robot.track_m;
  o.stall_current_A = cfg.driver.supply_V / cfg.motor.Ra_ohm;
  o.no_load_wheel_speed_rad_s = cfg.driver.supply_V / cfg.motor.Ke_V_s_per_rad;
  o.keep_repeated_rows = a.keep_repeated_rows;
  return o;
}

std::string wheelUnitWarning(const DriveLog& log, const LogReadOptions& o) {
  const double w0 = o.no_load_wheel_speed_rad_s;
  if (w0 <= 0 || log.wheel_samples == 0 ||
      double(log.wheel_samples_beyond_motor) <= kUnitErrorFraction * double(log.wheel_samples))
    return "";
  struct Unit {
    const char* name;
    double to_rad_s;
  };
  const Unit units[] = {{"rpm", 2 * kPi / 60}, {"deg/s", kPi / 180}};
  std::string likely = "a motor-shaft speed before the gearbox, or another unit";
  for (const Unit& u : units)
    if (log.max_wheel_speed_rad_s * u.to_rad_s <= w0) {
      char scale[120];
      std::snprintf(scale, sizeof scale,
                    "%s (--column-scale wheel_left_rad_s=%.11g,wheel_right_rad_s=%.11g)", u.name,
                    u.to_rad_s, u.to_rad_s);
      likely = scale;
      break;
    }
  char b[400];
  std::snprintf(b, sizeof b,
                "%.0f %% of the wheel speeds are beyond the motor's no-load speed %.3g rad/s "
                "(largest %.4g): likely in %s, not rad/s",
                100.0 * double(log.wheel_samples_beyond_motor) / double(log.wheel_samples), w0,
                log.max_wheel_speed_rad_s, likely.c_str());
  return b;
}

std::string saturationWarning(long saturated, long segments) {
  if (segments == 0 || 2 * saturated <= segments) return "";
  char b[300];
  std::snprintf(b, sizeof b,
                "%ld of %ld segments saturate a motor (its voltage or current at the limit): the "
                "twin cannot follow the log's wheel speeds; a unit error (rpm given as rad/s) "
                "or the wrong motor",
                saturated, segments);
  return b;
}

std::vector<std::string> sensorRateNotes(const DriveLog& log, const LogReadOptions& o) {
  std::vector<std::string> notes;
  for (const SensorRepeats& r : log.repeats) {
    if (r.slow_segments == 0) continue;
    char b[300];
    std::snprintf(b, sizeof b,
                  "%s: %.0f %% of the rows repeat the previous row exactly: a sensor slower than "
                  "the log's rows in %ld of %ld segments%s",
                  r.sensor.c_str(), 100 * r.fraction(), r.slow_segments, r.segments,
                  o.keep_repeated_rows ? " (kept: --keep-repeated-rows)" : "");
    notes.push_back(b);
  }
  if (log.rows_repeated_dropped > 0 || log.wheel_samples_interpolated > 0) {
    char b[300];
    std::snprintf(b, sizeof b,
                  "compared at the sensors' own rate: %ld rows with no new measurement dropped, "
                  "%ld repeated wheel-speed samples interpolated between the new ones",
                  log.rows_repeated_dropped, log.wheel_samples_interpolated);
    notes.push_back(b);
  }
  return notes;
}

void addSensorRates(nlohmann::json& j, const DriveLog& log) {
  j["sensors"] = nlohmann::json::array();
  for (const SensorRepeats& r : log.repeats)
    j["sensors"].push_back({{"sensor", r.sensor},
                            {"rows", r.rows},
                            {"rows_repeating_previous", r.repeated},
                            {"segments", r.segments},
                            {"segments_slower_than_rows", r.slow_segments}});
  j["rows_repeated_dropped"] = log.rows_repeated_dropped;
  j["wheel_samples_interpolated"] = log.wheel_samples_interpolated;
}

}  // namespace amr::cli
