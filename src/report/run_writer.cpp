#include "report/run_writer.h"

#include <cstdio>

#include "io/output_dir.h"
#include "io/timeseries_csv.h"
#include "report/summary_json.h"

namespace amr {

std::string scenarioFolder(const std::vector<ScenarioRun>& runs, const ScenarioRun& run) {
  return runs.size() == 1 ? "" : run.scenario->run.name + "/";
}

void writeRunData(const std::vector<ScenarioRun>& runs, const OutputDir& out) {
  nlohmann::json all;
  for (const auto& r : runs) {
    const std::string dir = scenarioFolder(runs, r);
    const nlohmann::json summary = summaryJson(r);
    writeTextFile(out.path(dir + "summary.json"), summary.dump(2) + "\n");
    writeStreamedFile(out.path(dir + "timeseries.csv"),
                      [&](std::ostream& os) { writeTimeseriesCsv(os, r.results); });
    all["experiments"][r.scenario->run.name] = summary;
  }
  if (runs.size() > 1) writeTextFile(out.path("summary.json"), all.dump(2) + "\n");
}

std::string comparisonTable(const std::vector<ScenarioRun>& runs) {
  std::string s;
  char buf[256];
  std::snprintf(buf, sizeof buf, "%-24s %-18s %8s %8s %9s %9s %10s %9s\n", "scenario", "backend",
                "time_s", "peak_A", "charge_Ah", "energy_Wh", "paper_Nms", "paper_As");
  s += buf;
  for (const auto& r : runs)
    for (const auto& b : r.results) {
      std::snprintf(buf, sizeof buf, "%-24s %-18s %8.2f %8.3f %9.5f %9.4f %10.3f %9.2f\n",
                    r.scenario->run.name.c_str(), b.backend.c_str(), b.duration_s,
                    b.peak_motor_current_A, b.charge_Ah, b.energy_Wh, b.paper_integrated_torque_Nms,
                    b.paper_current_figure_As);
      s += buf;
    }
  return s;
}

}  // namespace amr
