#include "io/run_writer.h"

#include <cstdio>

#include "io/output_dir.h"
#include "io/summary_json.h"
#include "io/timeseries_csv.h"
#include "physics/physics_backend.h"
#include "sim/analytic_backend.h"
#include "sim/inverse_run.h"

namespace amr {

ScenarioRun runScenario(const Scenario& sc, const RunOptions& opt) {
  ScenarioRun run{&sc, {}, {}};
  for (Variant v : opt.analytic_variants) {
    RunConfig cfg = sc.run;
    cfg.analytic.variant = v;
    run.results.push_back(runAnalytic(cfg));
  }
  if (opt.physics) run.results.push_back(runPhysics(sc.run));
  if (opt.physics_tracked) {
    RunConfig cfg = sc.run;
    cfg.pose_tracking = true;
    run.results.push_back(runPhysics(cfg));
  }
  const InverseTotals block =
      inverseOfProfile(sc.run.profile, sc.run.dt_s, sc.run.analyticAs(Variant::Paper), sc.run.motor,
                       sc.run.driver, sc.run.paper_torque_constant_Nm_per_A);
  run.summary = summaryJson(sc, run.results, block);
  return run;
}

std::string scenarioFolder(const std::vector<ScenarioRun>& runs, const ScenarioRun& run) {
  return runs.size() == 1 ? "" : run.scenario->run.name + "/";
}

void writeRunData(const std::vector<ScenarioRun>& runs, const OutputDir& out) {
  nlohmann::json all;
  for (const auto& r : runs) {
    const std::string dir = scenarioFolder(runs, r);
    writeTextFile(out.path(dir + "summary.json"), r.summary.dump(2) + "\n");
    writeStreamedFile(out.path(dir + "timeseries.csv"),
                      [&](std::ostream& os) { writeTimeseriesCsv(os, r.results); });
    all["experiments"][r.scenario->run.name] = r.summary;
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
