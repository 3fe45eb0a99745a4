#include "cli/sweep_command.h"

#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "cli/sweep_output.h"
#include "output/output_dir.h"
#include "report/summary_json.h"
#include "scenario/param_registry.h"
#include "scenario/scenario.h"
#include "sweep/sweep.h"

namespace amr::cli {
namespace {

struct SweepArgs {
  std::string scenario;
  std::string param, values, param2, values2;
  std::string backend = "both";
  std::string shard;  // "K/N" or empty
  int jobs = 0;       // 0: all cores
  std::string out = "sweep";
  LoadOptions load;
};
SweepArgs args;

// shard.json, its input files named relative to the output folder as summary.json names them (a
// shard's folder is copied off the cluster node it ran on).
std::string manifestText(const Scenario& base, const std::vector<SweepAxis>& axes, int k, int n,
                         const SweepTable& t, const OutputTarget& target) {
  ShardManifest m = shardManifest(base, axes, k, n, t);
  std::filesystem::path from = std::filesystem::absolute(target.path).lexically_normal();
  if (from.filename().empty()) from = from.parent_path();
  for (auto& path : m.files) path = shownPath(path.get<std::string>(), from.string());
  nlohmann::json j = manifestJson(m);
  j["paths_relative_to"] = "the output folder (--out)";
  return j.dump(2) + "\n";
}

int runSweep(const std::string& command) {
  const SweepArgs& a = args;
  if (a.param2.empty() != a.values2.empty())
    throw std::invalid_argument("--param2 and --values2 go together");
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
  writeSweepOutputs(t, target, a.shard.empty() ? "" : manifestText(base, axes, k, n, t, target));
  return 0;
}

// --param's help, from the registry: each sweepable key, its aliases and its unit.
std::string paramHelp() {
  std::string h = "a sweepable key of `amrtwin params --list`, or its alias:";
  const char* sep = " ";
  for (const ParamEntry& e : paramRegistry()) {
    if (!e.sweepable) continue;
    h += sep + e.name;
    for (size_t i = 0; i < e.aliases.size(); ++i) h += (i ? ", " : " (") + e.aliases[i];
    if (!e.aliases.empty()) h += ")";
    if (e.kind == ParamKind::Choice)
      h += " [a name]";
    else if (!e.unit.empty())
      h += " [" + e.unit + "]";
    sep = "; ";
  }
  return h;
}

}  // namespace

Command addSweepCommand(CLI::App& app) {
  SweepArgs& a = args;
  CLI::App* sweep =
      app.add_subcommand("sweep", "run a scenario over one or two parameters, in parallel");
  sweep->add_option("scenario", a.scenario, "scenario file")->required();
  sweep->add_option("--param", a.param, paramHelp())->required();
  sweep
      ->add_option("--values", a.values,
                   "FROM:TO:COUNT or a,b,c (SI units; preset names for battery_preset)")
      ->required();
  sweep->add_option("--param2", a.param2, "a second parameter (grid)");
  sweep->add_option("--values2", a.values2, "its values");
  sweep->add_option("--backend", a.backend, "analytic, physics or both")
      ->check(CLI::IsMember({"analytic", "physics", "both"}));
  sweep->add_option("--jobs", a.jobs, "threads (default: all cores)")->check(CLI::Range(1, 1024));
  sweep->add_option("--shard", a.shard,
                    "run only shard K of N (K/N), for a job array; merge with merge-sweeps");
  sweep->add_option("--out", a.out, "output folder");
  sweep->add_flag("--allow-large", a.load.allow_large, kAllowLargeHelp);
  return {sweep, runSweep};
}

}  // namespace amr::cli
