// Units at the edges: degrees and rpm, as files, flags and people give them, become radians and
// rad/s where they are read, and go back where they are shown; everything inside is SI.
#pragma once

#include "common/angles.h"

namespace amr {

constexpr double kRadPerSPerRpm = 2.0 * kPi / 60.0;

// Written as (x·π)/180 and (x·180)/π: the rounding every caller had inline, so no bit moves.
constexpr double degToRad(double deg) { return deg * kPi / 180; }
constexpr double radToDeg(double rad) { return rad * 180 / kPi; }
constexpr double rpmToRadPerS(double rpm) { return rpm * kRadPerSPerRpm; }
constexpr double radPerSToRpm(double rad_s) { return rad_s * (60.0 / (2.0 * kPi)); }

}  // namespace amr
