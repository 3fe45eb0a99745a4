#include "cli/sweep_commands.h"

#include <unistd.h>

#include <cstdio>
#include <nlohmann/json.hpp>
#include <thread>

#include "io/csv_format.h"
#include "io/embedded.h"
#include "output/output_dir.h"
#include "report/picture_support.h"
#include "report/sweep_chart.h"
#include "sweep/sweep.h"

namespace amr::cli {
namespace {

// `manifest`: a shard's shard.json, or empty for a whole sweep.
void writeOutputs(const SweepTable& t, const OutputTarget& target,
                  const std::string& manifest = "") {
  OutputDir out(target);
  writeTextFile(out.path("sweep.csv"), sweepTableCsv(t));
  if (!manifest.empty()) writeTextFile(out.path("shard.json"), manifest);
  nlohmann::json j;
  j["cases"] = t.rows.size();
  j["parameters"] = t.axes();
  // A case's point on the axes, as the reader knows each value.
  const auto point = [&](int row) {
    nlohmann::json o;
    for (const auto& ax : t.axes()) {
      const double v = t.rows[row][t.column(ax)];
      const ParamEntry* p = findParam(ax);
      o[ax] = p && p->kind == ParamKind::Choice ? nlohmann::json(axisValueText(*p, v))
                                                : nlohmann::json(v);
    }
    return o;
  };
  std::vector<std::string> notes;
  for (const auto& b : t.backends()) {
    const OptimumMargin m = optimumMargin(t, b);
    if (m.best < 0) {
      j["optimum"][b] = nullptr;  // every case saturated a motor or missed its goal
      continue;
    }
    nlohmann::json o = point(m.best);
    o["Wh_per_m"] = t.rows[m.best][t.column(b + ".Wh_per_m")];
    o["charge_Ah"] = t.rows[m.best][t.column(b + ".charge_Ah")];
    if (m.runner_up >= 0) {
      o["next_best"] = point(m.runner_up);
      o["lead_Wh_per_m"] = csvRounded(m.lead_Wh_per_m);
      o["models_disagree_Wh_per_m"] =
          m.compared ? nlohmann::json(csvRounded(m.spread_Wh_per_m)) : nlohmann::json(nullptr);
      o["within_noise"] = m.compared ? nlohmann::json(m.within_noise) : nlohmann::json(nullptr);
      if (m.within_noise)
        notes.push_back(b + "'s lowest case " + point(m.best).dump() + " leads the next, " +
                        point(m.runner_up).dump() + ", by " + showNumber(1e3 * m.lead_Wh_per_m) +
                        " mWh/m, less than the extended model and physics disagree there (" +
                        showNumber(1e3 * m.spread_Wh_per_m) +
                        " mWh/m): the sweep cannot tell the two apart");
    }
    j["optimum"][b] = o;
  }
  writeTextFile(out.path("sweep.json"), j.dump(2) + "\n");
  if constexpr (kPicturesBuilt) {
    writeSweepChart(out.path("sweep.png"), t);
    writeMissionsChart(out.path("sweep_missions.png"), t);
  } else
    std::fprintf(stderr, "amrtwin: note: %s: no sweep.png\n", kPicturesNotBuilt);
  out.commit();
  for (const auto& n : notes) std::fprintf(stderr, "amrtwin: note: %s\n", n.c_str());
  std::printf("%s\nwrote %s/ (sweep.csv, sweep.json%s%s)\n", j["optimum"].dump(2).c_str(),
              target.path.c_str(), kPicturesBuilt ? ", sweep.png" : "",
              manifest.empty() ? "" : ", shard.json");
}

// The shard.json beside a shard's sweep.csv.
std::string manifestPathOf(const std::string& csv) { return resolveRelative(csv, "shard.json"); }

// The shards' CSVs with the shard.json beside each, checked to be the parts of one sweep.
SweepTable mergeShardFiles(const std::vector<std::string>& files) {
  std::vector<std::pair<std::string, SweepTable>> shards;
  std::vector<ShardManifest> manifests;
  for (const auto& f : files) {
    const TextFile t = readText(f);
    shards.emplace_back(t.name, parseSweepCsv(t.text, t.name));
    const TextFile m = readText(manifestPathOf(f));
    manifests.push_back(parseShardManifest(m.text, m.name));
  }
  checkShards(shards, manifests);
  return mergeSweeps(shards);
}

}  // namespace

int runSweepCommand(const SweepArgs& a, const std::string& command) {
  const Scenario base = loadScenario(a.scenario, a.load);
  const OutputTarget target{a.out, inputFiles(base), command};
  checkFolderTarget(target);  // before the work: a refusal costs nothing
  const ParamEntry* p1 = sweepParam(a.param);
  std::vector<SweepAxis> axes{{p1, parseAxisValues(*p1, a.values)}};
  if (!a.param2.empty()) {
    const ParamEntry* p2 = sweepParam(a.param2);
    axes.push_back({p2, parseAxisValues(*p2, a.values2)});
  }
  if (axes.size() == 2 && axes[0].param == axes[1].param)  // the second would overwrite the first
    throw std::invalid_argument("--param2 '" + a.param2 + "': a parameter other than --param");
  std::vector<SweepCase> cases = sweepCases(axes);
  SweepBackends b;
  b.analytic = a.backend != "physics";
  b.physics = a.backend != "analytic";
  const SweepLayout layout = sweepLayout(base, axes, cases, b);
  int k = 0, n = 0;
  if (!a.shard.empty()) {
    char tail = 0;
    if (std::sscanf(a.shard.c_str(), "%d/%d%c", &k, &n, &tail) != 2)
      throw std::invalid_argument("--shard '" + a.shard + "': expected K/N, e.g. 2/8");
    cases = shardOf(cases, k, n);
  }
  const int jobs =
      a.jobs > 0 ? a.jobs : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  const bool tty = ::isatty(2);
  std::fprintf(stderr, "sweep: %zu cases on %d threads\n", cases.size(), jobs);
  const auto rows =
      runSweep(base, axes, cases, b, jobs, [&](int done, int total, const SweepRow& r) {
        if (!tty) return;
        std::fprintf(stderr, "\r[%3d/%3d] case %d done%s", done, total, r.c.index,
                     done == total ? "\n" : "   ");
        std::fflush(stderr);
      });
  const SweepTable t = sweepTable(axes, rows, &layout);
  writeOutputs(
      t, target,
      a.shard.empty() ? "" : manifestJson(shardManifest(base, axes, k, n, t)).dump(2) + "\n");
  return 0;
}

int mergeSweepsCommand(const std::vector<std::string>& files, const std::string& out,
                       const std::string& command) {
  OutputTarget target{out, files, command};
  for (const auto& f : files) target.inputs.push_back(manifestPathOf(f));
  checkFolderTarget(target);
  writeOutputs(mergeShardFiles(files), target);
  return 0;
}

}  // namespace amr::cli
