// libFuzzer target: the URDF loader and the lumped robot model built from it.
#include "common/input_error.h"
#include "fuzz_input.h"
#include "model/robot_model.h"
#include "urdf/urdf_loader.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string path = amr::fuzz::inputFile(data, size, "urdf/fuzz.urdf");
  try {
    const amr::TextFile f = amr::readText(path);
    amr::buildRobotModel(amr::loadUrdf(f.text, f.name));
  } catch (const amr::InputError&) {
  }
  return 0;
}
