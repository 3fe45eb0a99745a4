// The invariants every backend relies on, checked at its entry: a RunConfig built by hand or
// changed after loading (a test) is refused with the field instead of running into NaN or a
// division by zero.
#pragma once

#include <stdexcept>

#include "config/run_config.h"

namespace amr {

// The message names the run, the field, its value and what was expected.
struct InvalidRunConfig : std::invalid_argument {
  using std::invalid_argument::invalid_argument;
};

// Finite values; positive masses, inertias, wheel radius, track, gravity, time step, log
// interval, motor constants, supply voltage, contact stiffness and damping; a profile of
// positive duration; fractions within [0, 1]; the analytic parameters lumped from the description
// (lumpedAnalytic) among them. Throws InvalidRunConfig at the first that fails.
void validate(const RunConfig& cfg);

}  // namespace amr
