// Commanded-profile CSV (`amrtwin inverse` input) and the inverse-dynamics CSV it writes.
#pragma once

#include <string>

#include "sim/inverse_run.h"

namespace amr {

// Header `t,v,w` ([s], [m/s], [rad/s]) then one row per sample, t strictly increasing.
// Throws InputError naming the line and column of anything else.
SampledProfile readProfileCsv(const std::string& path);

std::string inverseCsv(const InverseOutput& out);
// The first line of every CSV inverseCsv writes (how amrtwin recognises its own files).
std::string inverseCsvHeader();

}  // namespace amr
