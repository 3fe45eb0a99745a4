// libFuzzer target: the waypoint CSV reader (a route as x,y[,v_max] lines).
#include "common/input_error.h"
#include "fuzz_input.h"
#include "io/waypoint_csv.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string path = amr::fuzz::inputFile(data, size, "waypoints.csv");
  try {
    amr::readWaypointCsv(path);
  } catch (const amr::InputError&) {
  }
  return 0;
}
