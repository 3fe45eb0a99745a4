// Angles in radians: π once, and a heading wrapped to [−π, π] (atan2 of its sine and cosine: an odd
// multiple of π comes back as π or −π, by the sign of its rounded sine).
#pragma once

#include <cmath>

namespace amr {

constexpr double kPi = 3.14159265358979323846;

inline double wrapAngle(double a_rad) { return std::atan2(std::sin(a_rad), std::cos(a_rad)); }

}  // namespace amr
