#include <catch2/catch.hpp>

#include "trajectory/trapezoid.h"

using namespace amr;

namespace {
double distance(const std::vector<TrapezoidPhase>& ph) {
  double d = 0;
  for (const auto& p : ph) d += p.v0 * p.duration_s + 0.5 * p.a * p.duration_s * p.duration_s;
  return d;
}
double duration(const std::vector<TrapezoidPhase>& ph) {
  double t = 0;
  for (const auto& p : ph) t += p.duration_s;
  return t;
}
}  // namespace

TEST_CASE("trapezoid: 1 m at 0.5 m/s, 0.5 m/s² takes 1 s up, 1 s cruise, 1 s down") {
  const auto ph = trapezoid(1.0, 0, 0, 0.5, 0.5);
  REQUIRE(ph.size() == 3);
  CHECK(ph[0].duration_s == Approx(1.0));
  CHECK(ph[1].duration_s == Approx(1.0));
  CHECK(ph[2].duration_s == Approx(1.0));
  CHECK(distance(ph) == Approx(1.0));
}

TEST_CASE("trapezoid: too short to cruise gives a triangle with peak sqrt(a·d)") {
  const auto ph = trapezoid(0.18, 0, 0, 0.5, 0.5);  // peak sqrt(0.09) = 0.3 m/s
  REQUIRE(ph.size() == 2);
  CHECK(ph[1].v0 == Approx(0.3));
  CHECK(duration(ph) == Approx(1.2));
  CHECK(distance(ph) == Approx(0.18));
}

TEST_CASE("trapezoid: end speeds, and an unreachable one") {
  const auto ph = trapezoid(2.0, 0.2, 0.4, 0.5, 1.0);
  CHECK(distance(ph) == Approx(2.0));
  CHECK(ph.front().v0 == Approx(0.2));
  const auto& last = ph.back();
  CHECK(last.v0 + last.a * last.duration_s == Approx(0.4));
  CHECK(trapezoid(0.01, 0.0, 1.0, 1.0, 1.0).empty());  // needs 0.5 m to reach 1 m/s
}
