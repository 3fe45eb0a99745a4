#include "report/sweep_chart.h"

#include <algorithm>
#include <cstdio>
#include <map>

#include "report/plot.h"

namespace amr {

void writeSweepChart(const std::string& path, const SweepTable& t) {
  const auto axes = t.axes();
  const auto backends = t.backends();
  const int x = t.column(axes.at(0));
  std::vector<Series> series;
  double y_lo = 1e300, y_hi = -1e300;
  auto add = [&](const std::string& label, const std::string& backend,
                 const std::vector<size_t>& rows, Eigen::Vector3i rgb) {
    const int y = t.column(backend + ".Wh_per_m");
    Series s{label, {}, {}, rgb};
    for (size_t r : rows) {
      s.x.push_back(t.rows[r][x]);
      s.y.push_back(1e3 * t.rows[r][y]);  // mWh/m
      y_lo = std::min(y_lo, s.y.back());
      y_hi = std::max(y_hi, s.y.back());
    }
    series.push_back(s);
  };
  std::vector<std::pair<std::string, double>> optima;
  if (axes.size() == 1) {
    std::vector<size_t> all(t.rows.size());
    for (size_t i = 0; i < all.size(); ++i) all[i] = i;
    for (const auto& b : backends) {
      add(b, b, all, backendColour(b));
      const int best = optimumRow(t, b);
      if (best >= 0) optima.push_back({b, t.rows[best][x]});
    }
  } else {  // one line per value of the second parameter, for the last backend (physics if run)
    const std::string b = backends.back();
    const int second = t.column(axes[1]);
    std::map<double, std::vector<size_t>> groups;
    for (size_t i = 0; i < t.rows.size(); ++i) groups[t.rows[i][second]].push_back(i);
    static const Eigen::Vector3i kPalette[] = {{31, 119, 180},  {214, 39, 40},  {44, 160, 44},
                                               {148, 103, 189}, {255, 127, 14}, {140, 86, 75}};
    int k = 0;
    for (const auto& [value, rows] : groups) {
      char label[96];
      std::snprintf(label, sizeof label, "%s, %s = %g", b.c_str(), axes[1].c_str(), value);
      add(label, b, rows, kPalette[k++ % 6]);
    }
  }
  for (const auto& [b, xo] : optima) {
    char label[96];
    std::snprintf(label, sizeof label, "lowest, %s: %g", b.c_str(), xo);
    series.push_back({label, {xo, xo}, {y_lo, y_hi}, backendColour(b), 1.2, true});
  }
  linePlot(path,
           {"Energy per metre of route (from the battery)", axes[0], "energy per metre [mWh/m]"},
           series);
}

}  // namespace amr
