#include "cli/log_flags.h"

#include <cstdlib>
#include <map>

#include "cli/command.h"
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
  return o;
}

}  // namespace amr::cli
