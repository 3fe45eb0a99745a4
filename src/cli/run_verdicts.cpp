#include "cli/run_verdicts.h"

#include <string>

#include "sizing/motor_sizing.h"

namespace amr::cli {

bool undersizedRefusal(const std::vector<std::string>& reports, bool allow, std::FILE* err) {
  bool any = false;
  for (const std::string& report : reports) {
    if (report.empty()) continue;
    any = true;
    size_t from = 0;
    for (size_t nl; (nl = report.find('\n', from)) != std::string::npos; from = nl + 1)
      std::fprintf(err, "%s%s\n", allow ? "warning: " : "", report.substr(from, nl - from).c_str());
  }
  if (any && !allow)
    std::fprintf(err,
                 "amrtwin: error: undersized motor: refused before running, nothing written "
                 "(--allow-undersized runs it anyway, flagged in the result)\n");
  return any && !allow;
}

bool undersizedRefusal(const std::vector<Scenario>& loaded, bool allow, std::FILE* err) {
  std::vector<std::string> reports;
  for (const auto& sc : loaded)
    reports.push_back(sizingReport(sizeMotors(sc.run), sc.run.name, sc.motor_path));
  return undersizedRefusal(reports, allow, err);
}

int reportVerdicts(const std::vector<ScenarioRun>& runs, bool strict, std::FILE* out) {
  int n = 0;
  auto print = [out](const char* label, const ScenarioRun& run, const ScenarioWarning& w) {
    std::fprintf(out, "%s: %s%s%s: %s: %s\n", label, run.scenario->run.name.c_str(),
                 w.backend.empty() ? "" : " ", w.backend.c_str(), w.warning.kind.c_str(),
                 w.warning.message.c_str());
  };
  for (const auto& run : runs) {
    for (const ScenarioWarning& w : run.notes()) print("note", run, w);
    for (const ScenarioWarning& w : run.warnings()) {
      print("warning", run, w);
      ++n;
    }
  }
  if (n == 0) return 0;
  std::fprintf(out, "%d warning(s): %s did not do what was asked%s\n", n,
               runs.size() == 1 ? "the run" : "some runs",
               strict ? " (--strict: exit status 3)" : "");
  return strict ? kExitRunFailedStrict : 0;
}

}  // namespace amr::cli
