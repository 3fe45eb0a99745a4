// Commanded-profile CSV (`amrtwin inverse` input) and the inverse-dynamics CSV it writes.
#pragma once

#include <functional>
#include <string>

#include "sizing/inverse_run.h"

namespace amr {

// Header `t,v,w` ([s], [m/s], [rad/s]) then one row per sample, t strictly increasing, each
// handed to `sink` as it is read: a file of any length in bounded memory. Throws InputError naming
// the line and column of anything else (rows before it have been handed on). Returns the rows.
using ProfileSampleSink = std::function<void(double t_s, double v_m_s, double w_rad_s)>;
long streamProfileCsv(const std::string& path, const ProfileSampleSink& sink);
// The same, held whole (for a profile known to be small).
SampledProfile readProfileCsv(const std::string& path);

// The inverse-dynamics CSV: this header line, then one inverseCsvLine a row (each with its '\n').
// The header is how amrtwin recognises its own files.
std::string inverseCsvHeader();
std::string inverseCsvLine(const InverseRow& row);

}  // namespace amr
