#include "cli/merge_sweeps_command.h"

#include <string>
#include <vector>

#include "cli/sweep_output.h"
#include "io/embedded.h"
#include "output/output_dir.h"
#include "sweep/sweep.h"

namespace amr::cli {
namespace {

struct MergeSweepsArgs {
  std::vector<std::string> files;  // the shards' sweep.csv
  std::string out = "sweep";
};
MergeSweepsArgs args;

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

int runMergeSweeps(const std::string& command) {
  const std::vector<std::string>& files = args.files;
  const std::string& out = args.out;
  OutputTarget target{out, files, command};
  for (const auto& f : files) target.inputs.push_back(manifestPathOf(f));
  checkFolderTarget(target);
  writeSweepOutputs(mergeShardFiles(files), target);
  return 0;
}

}  // namespace

Command addMergeSweepsCommand(CLI::App& app) {
  CLI::App* merge =
      app.add_subcommand("merge-sweeps", "merge the sweep.csv of several shards into one result");
  merge->add_option("files", args.files, "sweep.csv of every shard")->required();
  merge->add_option("--out", args.out, "output folder");
  return {merge, runMergeSweeps};
}

}  // namespace amr::cli
