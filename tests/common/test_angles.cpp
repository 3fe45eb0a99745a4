// common/angles.h: π once, and the heading wrap every route, order and profile uses.
#include <catch2/catch.hpp>
#include <cmath>

#include "common/angles.h"

using namespace amr;

namespace {
// atan2 of a rounded sine and cosine: a few ulps of π.
constexpr double kWrapRounding_rad = 1e-14;
}  // namespace

TEST_CASE("angles: pi is the double nearest pi") { CHECK(kPi == std::acos(-1.0)); }

TEST_CASE("angles: a heading wraps to one turn about zero, whole turns removed") {
  CHECK(wrapAngle(0.25) == Approx(0.25).margin(kWrapRounding_rad));
  CHECK(wrapAngle(0.25 + 4 * kPi) == Approx(0.25).margin(kWrapRounding_rad));
  CHECK(wrapAngle(-0.25 - 6 * kPi) == Approx(-0.25).margin(kWrapRounding_rad));
  // Just past half a turn either way comes back from the other side.
  CHECK(wrapAngle(kPi + 0.5) == Approx(-kPi + 0.5).margin(kWrapRounding_rad));
  CHECK(wrapAngle(-kPi - 0.5) == Approx(kPi - 0.5).margin(kWrapRounding_rad));
  // Three half turns: half a turn back.
  CHECK(wrapAngle(1.5 * kPi) == Approx(-0.5 * kPi).margin(kWrapRounding_rad));
  CHECK(std::abs(wrapAngle(3 * kPi)) == Approx(kPi).margin(kWrapRounding_rad));
}
