// libFuzzer target: the commanded-profile CSV reader (`amrtwin inverse` input).
#include "common/input_error.h"
#include "fuzz_input.h"
#include "io/profile_csv.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string path = amr::fuzz::inputFile(data, size, "profile.csv");
  try {
    amr::readProfileCsv(path);
  } catch (const amr::InputError&) {
  }
  return 0;
}
