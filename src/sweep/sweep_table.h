// A sweep's table, kept in memory and written once as its CSV, and read back from shards' CSVs to
// merge them. And the manifest a shard writes beside its CSV, so that a merge takes only the
// shards of one sweep, each case once.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "sweep/sweep.h"

namespace amr {

struct SweepTable {
  std::vector<std::string> columns;
  std::vector<std::vector<double>> rows;  // sorted by case

  int column(const std::string& name) const;  // -1 if absent
  std::vector<std::string> backends() const;  // prefixes of the "<backend>.Wh_per_m" columns
  std::vector<std::string> axes() const;      // the swept parameters' columns
};

// A sweep's rows as its table: case, the axis values, then per backend duration_s, distance_m,
// charge_Ah, energy_Wh, Wh_per_m, peak_motor_current_A, saturated (a motor hit a limit: 1),
// goal_missed (1: the end pose beyond the goal tolerance, or the battery stopped the run before
// the drives asked were done, or before it completed one: its Wh per metre is then no figure to
// rank; results/run_verdict.h); with a battery or missions also missions,
// soc_end, min_voltage_V, emptied. Every value is rounded as the CSV writes it (io/csv_format.h),
// so a sweep run whole and one merged from its shards' CSVs are the same table, and write the
// same bytes.
// The result columns come from `layout` (sweep.h) when given (a shard without cases has the
// columns of the others: it merges), else from the first row.
SweepTable sweepTable(const std::vector<SweepAxis>& axes, const std::vector<SweepRow>& rows,
                      const SweepLayout* layout = nullptr);
// Throws InputError with the file and line of anything malformed (a file cut short included).
SweepTable parseSweepCsv(const std::string& text, const std::string& source);
// Concatenates shards: same columns, no case twice; throws InputError naming the offending file.
SweepTable mergeSweeps(const std::vector<std::pair<std::string, SweepTable>>& shards);
std::string sweepTableCsv(const SweepTable& t);

// shard.json: the shard K, its cases, the input files as given, and under "sweep" what the
// shards of one sweep share: FNV-1a 64 hashes of the scenario, URDF and motor texts, the axes and
// their values, the CSV columns, N and the number of cases. No times, hosts or absolute paths
// beyond those the user gave.
struct ShardManifest {
  std::string source;  // the shard.json, as errors name it
  int k = 0;
  std::vector<int> cases;
  nlohmann::json files, sweep;
};
ShardManifest shardManifest(const Scenario& base, const std::vector<SweepAxis>& axes, int k, int n,
                            const SweepTable& shard);
nlohmann::json manifestJson(const ShardManifest& m);
ShardManifest parseShardManifest(const std::string& text, const std::string& source);
// Throws InputError naming the file and the problem unless every CSV holds the cases and columns
// of its manifest, all manifests describe one sweep, and together they hold each case once.
void checkShards(const std::vector<std::pair<std::string, SweepTable>>& csvs,
                 const std::vector<ShardManifest>& manifests);

// The case with the lowest Wh per metre for a backend, among those without motor saturation and
// that reached their goal (-1 if none).
int optimumRow(const SweepTable& t, const std::string& backend);

// Whether a sweep tells its optimum from the next-best case. The twin's two independent models
// (the extended analytic model and contact physics) bracket what it knows: where they disagree on
// a case's Wh per metre by more than the optimum's lead over the next-best case, the ranking of
// those two cases is within the twin's own uncertainty.
struct OptimumMargin {
  int best = -1, runner_up = -1;  // rows; -1: none
  double lead_Wh_per_m = 0;       // runner-up minus best
  // The larger disagreement of the extended model and physics at the best and the runner-up
  // (whichever backend's optimum this is: the paper's variant is known to be approximate, and
  // physics:tracked is physics under another controller).
  double spread_Wh_per_m = 0;
  bool compared = false;      // the sweep ran both the extended model and physics
  bool within_noise = false;  // compared and lead < spread
};
OptimumMargin optimumMargin(const SweepTable& t, const std::string& backend);

}  // namespace amr
