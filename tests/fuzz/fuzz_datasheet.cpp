// libFuzzer target: the motor datasheet reader and the parameters derived from it.
#include "common/input_error.h"
#include "fuzz_input.h"
#include "io/datasheet_loader.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string path = amr::fuzz::inputFile(data, size, "urdf/motors/fuzz.yaml");
  try {
    amr::deriveMotor(amr::loadMotorDatasheet(path));
  } catch (const amr::InputError&) {
  }
  return 0;
}
