// The skidpad's charts against the circle's radius (in place at 0), measured and modelled:
// resistance moment, wheel and bus power, effective-track ratio.
#pragma once

#include "output/output_dir.h"
#include "run/skidpad.h"

namespace amr {

// Writes resistance_moment.png, power.png and track_ratio.png into `out`.
void writeSkidpadCharts(const SkidpadResult& r, const OutputDir& out);

}  // namespace amr
