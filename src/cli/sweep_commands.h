// `amrtwin sweep` and `amrtwin merge-sweeps`: flags in, library calls, files and progress out.
#pragma once

#include <string>
#include <vector>

namespace amr::cli {

struct SweepArgs {
  std::string scenario;
  std::string param, values, param2, values2;
  std::string backend = "both";
  std::string shard;  // "K/N" or empty
  int jobs = 0;       // 0: all cores
  std::string out = "sweep";
};

int runSweepCommand(const SweepArgs& a);
int mergeSweepsCommand(const std::vector<std::string>& files, const std::string& out);

}  // namespace amr::cli
