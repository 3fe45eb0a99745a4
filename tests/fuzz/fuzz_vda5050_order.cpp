// libFuzzer target: the VDA 5050 order reader (a route from a fleet manager).
#include "common/input_error.h"
#include "fuzz_input.h"
#include "io/vda5050_order.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string path = amr::fuzz::inputFile(data, size, "order.json");
  try {
    amr::readVda5050Order(path);
  } catch (const amr::InputError&) {
  }
  return 0;
}
