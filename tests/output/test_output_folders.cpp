// Output folders made by runs that start together: the shards of a Slurm job array, each writing
// OUT/shards/K/ under the same missing OUT/shards/ (cli.slurm_sweep once lost a shard to this).
#include <atomic>
#include <catch2/catch.hpp>
#include <filesystem>
#include <thread>

#include "../io/temp_dir.h"
#include "output/staging_names.h"

using namespace amr;
namespace fs = std::filesystem;

TEST_CASE("runs that make the same missing parent folder at once all get their folders") {
  test::TempDir dir("folders");
  constexpr int kRuns = 4, kRounds = 200;  // a lost race shows within a few rounds on 2 cores
  int failures = 0;
  for (int round = 0; round < kRounds; ++round) {
    const fs::path shards = fs::path(dir.path("r" + std::to_string(round))) / "shards";
    std::atomic<int> ready{0}, failed{0};
    std::vector<std::thread> runs;
    for (int k = 0; k < kRuns; ++k)
      runs.emplace_back([&, k] {
        ++ready;
        while (ready < kRuns) std::this_thread::yield();  // start together
        try {
          const auto made = createFolders(shards / std::to_string(k));
          if (made.empty() || made.back() != shards / std::to_string(k)) ++failed;
        } catch (const std::exception&) {
          ++failed;
        }
      });
    for (auto& t : runs) t.join();
    failures += failed;
    for (int k = 0; k < kRuns; ++k) CHECK(fs::is_directory(shards / std::to_string(k)));
  }
  CHECK(failures == 0);
}
