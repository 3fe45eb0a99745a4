#include "replay/wheel_smoothing.h"

#include <algorithm>
#include <cmath>

namespace amr {

double speedQuantum(const std::vector<double>& w) {
  // Steps within this of 0 are rounding of equal values (a log's decimal text), not a quantum.
  constexpr double kRounding = 1e-9;
  double q = 0;
  for (size_t i = 1; i < w.size(); ++i) {
    const double d = std::abs(w[i] - w[i - 1]);
    if (d > kRounding && (q == 0 || d < q)) q = d;
  }
  return q;
}

double smoothingHalfWidth_s(const LogSegment& seg, double wheel_radius_m) {
  const size_t n = seg.size();
  if (n < 3) return 0;
  std::vector<double> dt(n - 1);
  for (size_t i = 1; i < n; ++i) dt[i - 1] = seg.t_s[i] - seg.t_s[i - 1];
  std::nth_element(dt.begin(), dt.begin() + long(dt.size() / 2), dt.end());
  const double step_s = dt[dt.size() / 2];
  const double q =
      std::max(speedQuantum(seg.wheel_left_rad_s), speedQuantum(seg.wheel_right_rad_s));
  const double h =
      std::sqrt(kQuantisationSlopeFactor * q * step_s * wheel_radius_m / kSmoothedAccelNoise_m_s2);
  return std::min(h, kMaxSmoothing_s);
}

std::vector<double> smoothedSeries(const std::vector<double>& t, const std::vector<double>& y,
                                   double h_s) {
  const size_t n = t.size();
  std::vector<double> out(y);
  if (!(h_s > 0)) return out;
  size_t lo = 0;
  for (size_t i = 0; i < n; ++i) {
    while (t[i] - t[lo] >= h_s) ++lo;
    // Σw, Σw·u, Σw·u², Σw·y, Σw·u·y with u = t_j − t_i.
    double s0 = 0, s1 = 0, s2 = 0, sy = 0, suy = 0;
    int weighted = 0;
    for (size_t j = lo; j < n && t[j] - t[i] < h_s; ++j) {
      const double u = t[j] - t[i], w = 1 - std::abs(u) / h_s;
      if (w <= 0) continue;
      ++weighted;
      s0 += w;
      s1 += w * u;
      s2 += w * u * u;
      sy += w * y[j];
      suy += w * u * y[j];
    }
    const double det = s0 * s2 - s1 * s1;
    if (weighted >= 2 && det > 1e-12 * s0 * s2) out[i] = (s2 * sy - s1 * suy) / det;
  }
  return out;
}

}  // namespace amr
