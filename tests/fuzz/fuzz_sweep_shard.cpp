// libFuzzer target: the sweep-shard reader and the merge of a shard with itself (which must refuse
// the duplicate cases cleanly).
#include "common/input_error.h"
#include "fuzz_input.h"
#include "sweep/sweep_table.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string path = amr::fuzz::inputFile(data, size, "shard.csv");
  try {
    const amr::TextFile f = amr::readText(path);
    const amr::SweepTable t = amr::parseSweepCsv(f.text, f.name);
    amr::mergeSweeps({{f.name, t}, {f.name + "#2", t}});
  } catch (const amr::InputError&) {
  }
  return 0;
}
