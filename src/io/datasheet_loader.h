// Reads a motor datasheet file (YAML, datasheet units: rpm, kg·cm, mH, g·cm²) into SI.
#pragma once

#include <string>

#include "motor/datasheet.h"

namespace amr {

MotorDatasheet loadMotorDatasheet(const std::string& path);

}  // namespace amr
