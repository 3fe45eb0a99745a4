// libFuzzer target: the scenario reader (YAML, and through it the URDF, motor file and route).
#include "common/input_error.h"
#include "fuzz_input.h"
#include "scenario/scenario.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string path = amr::fuzz::inputFile(data, size, "worlds/fuzz.yaml");
  try {
    amr::loadScenario(path);
  } catch (const amr::InputError&) {
  }
  return 0;
}
