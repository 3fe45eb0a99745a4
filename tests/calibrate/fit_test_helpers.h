// What the calibration tests share: the default scenario, fit parameters by name, an estimate by
// name, and the coverage a recovered value is held to.
#pragma once

#include <catch2/catch.hpp>
#include <cmath>
#include <initializer_list>
#include <string>
#include <vector>

#include "calibrate/fit_problem.h"

namespace amr::test {

inline const Scenario& defaultScenario() {
  static const Scenario sc = loadScenario(kDefaultScenario);
  return sc;
}

inline std::vector<const FitParameter*> named(std::initializer_list<const char*> names) {
  std::vector<const FitParameter*> out;
  for (const char* n : names) out.push_back(&fitParameter(n, {"test", 0, "fit"}));
  return out;
}

inline const ParameterEstimate& estimate(const FitReport& r, const std::string& name) {
  for (const auto& p : r.params)
    if (p.name == name) return p;
  FAIL("no estimate of " << name);
  return r.params.front();
}

// A recovered value lies within this many of its standard errors of the truth: a correctly
// stated error covers it 99.7 % of the time, and the seeds are fixed (deterministic).
constexpr double kCoverage = 3.0;

// The fit found `name` and its value covers the truth (kCoverage standard errors, plus an
// allowance for a model that differs from the log's maker).
inline void checkRecovered(const FitReport& r, const std::string& name, double truth,
                           double allowance = 0) {
  const ParameterEstimate& e = estimate(r, name);
  INFO(name << ": " << e.value << " +- " << e.std_error << " (truth " << truth << ")");
  REQUIRE(e.identifiable);
  CHECK(std::abs(e.value - truth) < kCoverage * e.std_error + allowance);
}

}  // namespace amr::test
