#include "report/run_writer.h"

#include <cstdio>

#include "io/timeseries_csv.h"
#include "output/output_dir.h"
#include "report/run_answer.h"
#include "report/summary_json.h"

namespace amr {

std::string scenarioFolder(size_t scenarios, const ScenarioRun& run) {
  return scenarios == 1 ? "" : run.scenario->run.name + "/";
}

std::string scenarioFolder(const std::vector<ScenarioRun>& runs, const ScenarioRun& run) {
  return scenarioFolder(runs.size(), run);
}

void writeRunData(const std::vector<ScenarioRun>& runs, const OutputDir& out) {
  nlohmann::json all;
  for (const auto& r : runs) {
    const std::string dir = scenarioFolder(runs, r);
    const nlohmann::json summary = summaryJson(r, out.destination().string());
    writeTextFile(out.path(dir + "summary.json"), summary.dump(2) + "\n");
    writeStreamedFile(out.path(dir + "timeseries.csv"),
                      [&](std::ostream& os) { writeTimeseriesCsv(os, r.results); });
    all["experiments"][r.scenario->run.name] = summary;
  }
  if (runs.size() > 1) writeTextFile(out.path("summary.json"), all.dump(2) + "\n");
}

std::string shiftHeadline(const ScenarioRun& run) {
  const BackendResult* trusted = nullptr;  // contact physics if run, else the extended model
  for (const auto& b : run.results)
    if (b.battery.present && !b.battery.missions.empty() &&
        (!trusted || b.backend == "physics" ||
         (b.backend == "analytic:extended" && trusted->backend != "physics")))
      trusted = &b;
  if (!trusted) return "";
  const BatteryReport& B = trusted->battery;
  const double n = static_cast<double>(B.missions.size());
  char empty[64] = "not emptied in the run", buf[512];
  if (B.emptied) std::snprintf(empty, sizeof empty, "%.2f h to empty", B.time_to_empty_s / 3600);
  std::snprintf(buf, sizeof buf,
                "shift: %s (%s, the backend to trust: %s): %s%d missions per charge, %s, "
                "%.3g Wh per mission, %.1f s a mission\n",
                run.scenario->run.name.c_str(), B.model.c_str(),
                trusted->backend == "physics" ? "contact physics" : "the extended model",
                B.emptied ? "" : "at least ", B.missions_completed, empty,
                B.missions.back().energy_Wh / n, B.missions.back().t_end_s / n);
  return buf;
}

std::string comparisonTable(const std::vector<ScenarioRun>& runs) {
  std::vector<const ScenarioRun*> all;
  for (const auto& r : runs) all.push_back(&r);
  std::string s;
  for (const std::string& line : runAnswer(all).lines) s += line + "\n";
  s += "\n";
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
