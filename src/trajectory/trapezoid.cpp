#include "trajectory/trapezoid.h"

#include <algorithm>
#include <cmath>

namespace amr {

std::vector<TrapezoidPhase> trapezoid(double d, double vs, double ve, double vmax, double a) {
  // Distance to change speed between v1 and v2 at acceleration a: |v2² − v1²| / (2a).
  if (std::abs(ve * ve - vs * vs) / (2 * a) > d * (1 + 1e-12)) return {};
  // Peak speed if there is no cruise: d = (vp² − vs²)/2a + (vp² − ve²)/2a.
  const double vp = std::min(vmax, std::sqrt(a * d + 0.5 * (vs * vs + ve * ve)));
  const double d_acc = (vp * vp - vs * vs) / (2 * a), d_dec = (vp * vp - ve * ve) / (2 * a);
  const double d_cruise = std::max(0.0, d - d_acc - d_dec);
  std::vector<TrapezoidPhase> out;
  auto add = [&](double T, double v0, double acc) {
    if (T > 0) out.push_back({T, v0, acc});
  };
  add((vp - vs) / a, vs, a);
  add(vp > 0 ? d_cruise / vp : 0.0, vp, 0.0);
  add((vp - ve) / a, vp, -a);
  return out;
}

}  // namespace amr
