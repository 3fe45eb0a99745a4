// Commanded-profile CSV (`amrtwin inverse` input) and the inverse-dynamics CSV it writes.
#pragma once

#include <string>

#include "sim/inverse_run.h"

namespace amr {

// Header `t,v,w` ([s], [m/s], [rad/s]) then one row per sample, t strictly increasing.
// Throws InputError naming the line and column of anything else.
SampledProfile readProfileCsv(const std::string& path);

// The inverse-dynamics CSV: this header line, then one inverseCsvLine a row (each with its '\n').
// The header is how amrtwin recognises its own files.
std::string inverseCsvHeader();
std::string inverseCsvLine(const InverseRow& row);

}  // namespace amr
