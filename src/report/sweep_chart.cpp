#include "report/sweep_chart.h"

#include <algorithm>
#include <cstdio>
#include <map>

#include "report/plot.h"

namespace amr {
namespace {

// The registry entry of a choice axis (battery.preset): its values are names; else nullptr.
const ParamEntry* choiceAxis(const std::string& axis) {
  const ParamEntry* p = findParam(axis);
  return p && p->kind == ParamKind::Choice ? p : nullptr;
}

// A swept value as a reader knows it: a choice's name (a battery preset's), else the number.
std::string valueText(const std::string& axis, double v) {
  if (const ParamEntry* p = choiceAxis(axis)) return axisValueText(*p, v);
  char s[32];
  std::snprintf(s, sizeof s, "%g", v);
  return s;
}

// An axis as a chart names it: its registry key with the entry's unit ("limits.v_max_m_s [m/s]").
struct AxisLabel {
  std::string name, unit;
  std::string axis() const { return unit.empty() ? name : name + " [" + unit + "]"; }
};
AxisLabel labelOf(const std::string& column) {
  const ParamEntry* p = findParam(column);
  return {column, p ? p->unit : ""};
}

// One line (or set of bars): a backend's Wh per metre over some of the table's rows.
struct Line {
  std::string label, backend;
  std::vector<size_t> rows;
  Eigen::Vector3i rgb;
};

// Bars for a first axis of names (battery presets): one category per value, in the table's order.
void writeBars(const std::string& path, const SweepTable& t, const std::vector<Line>& lines,
               const PlotFrame& frame) {
  const std::string axis = t.axes().at(0);
  const int x = t.column(axis);
  std::vector<double> values;
  for (const auto& r : t.rows)
    if (std::find(values.begin(), values.end(), r[x]) == values.end()) values.push_back(r[x]);
  std::vector<std::string> categories;
  for (double v : values) categories.push_back(valueText(axis, v));
  std::vector<BarGroup> groups;
  for (const Line& l : lines) {
    const int y = t.column(l.backend + ".Wh_per_m");
    BarGroup g{l.label, std::vector<double>(values.size(), 0.0), l.rgb};
    for (size_t r : l.rows) {
      const auto at = std::find(values.begin(), values.end(), t.rows[r][x]) - values.begin();
      g.values[static_cast<size_t>(at)] = 1e3 * t.rows[r][y];  // mWh/m
    }
    groups.push_back(g);
  }
  barPlot(path, frame, categories, groups);
}

}  // namespace

void writeSweepChart(const std::string& path, const SweepTable& t) {
  const auto axes = t.axes();
  const auto backends = t.backends();
  const int x = t.column(axes.at(0));
  const bool bars = choiceAxis(axes[0]) != nullptr;
  std::vector<Line> lines;
  std::vector<std::pair<std::string, double>> optima;
  if (axes.size() == 1) {
    std::vector<size_t> all(t.rows.size());
    for (size_t i = 0; i < all.size(); ++i) all[i] = i;
    for (const auto& b : backends) {
      const int best = optimumRow(t, b);
      if (best >= 0) optima.push_back({b, t.rows[best][x]});
      // Bars carry no marker: the lowest is named in the legend, unless every bar is as low (a
      // pack changes the energy at its terminals only when a motor meets its limits).
      std::string label = b;
      if (bars && best >= 0) {
        const int y = t.column(b + ".Wh_per_m");
        const bool tie = std::all_of(t.rows.begin(), t.rows.end(),
                                     [&](const auto& r) { return r[y] == t.rows[best][y]; });
        label += tie ? " (the same for every value)"
                     : " (lowest: " + valueText(axes[0], t.rows[best][x]) + ")";
      }
      lines.push_back({label, b, all, backendColour(b)});
    }
  } else {  // one line per value of the second parameter, for the last backend (physics if run)
    const std::string b = backends.back();
    const int second = t.column(axes[1]);
    std::map<double, std::vector<size_t>> groups;
    for (size_t i = 0; i < t.rows.size(); ++i) groups[t.rows[i][second]].push_back(i);
    static const Eigen::Vector3i kPalette[] = {{31, 119, 180},  {214, 39, 40},  {44, 160, 44},
                                               {148, 103, 189}, {255, 127, 14}, {140, 86, 75}};
    int k = 0;
    for (const auto& [value, rows] : groups)
      lines.push_back({b + ", " + labelOf(axes[1]).name + " = " + valueText(axes[1], value) + " " +
                           labelOf(axes[1]).unit,
                       b, rows, kPalette[k++ % 6]});
  }
  // A lowest case the extended model and physics cannot tell from the next (sweep.json
  // within_noise) is said in the title: the legend keeps to one short line per entry.
  bool within_noise = false;
  for (const auto& b : backends) within_noise = within_noise || optimumMargin(t, b).within_noise;
  const PlotFrame frame{within_noise ? "Energy per metre (battery); lowest case within the models' "
                                       "spread"
                                     : "Energy per metre of route (from the battery); marks: the "
                                       "cases run",
                        labelOf(axes[0]).axis(), "energy per metre [mWh/m]"};
  if (bars) return writeBars(path, t, lines, frame);

  std::vector<Series> series;
  double y_lo = 1e300, y_hi = -1e300;
  for (const Line& l : lines) {
    const int y = t.column(l.backend + ".Wh_per_m");
    Series s{l.label, {}, {}, l.rgb};
    s.markers = true;
    for (size_t r : l.rows) {
      s.x.push_back(t.rows[r][x]);
      s.y.push_back(1e3 * t.rows[r][y]);  // mWh/m
      y_lo = std::min(y_lo, s.y.back());
      y_hi = std::max(y_hi, s.y.back());
    }
    series.push_back(s);
  }
  for (const auto& [b, xo] : optima) {
    series.push_back({"lowest, " + b + ": " + valueText(axes[0], xo) + " " + labelOf(axes[0]).unit,
                      {xo, xo},
                      {y_lo, y_hi},
                      backendColour(b),
                      1.2,
                      true});
  }
  linePlot(path, frame, series);
}

bool writeMissionsChart(const std::string& path, const SweepTable& t) {
  const auto axes = t.axes();
  if (axes.size() != 1 || choiceAxis(axes[0])) return false;
  const int x = t.column(axes[0]);
  std::vector<Series> series;
  for (const auto& b : t.backends()) {
    const int col = t.column(b + ".missions");
    if (col < 0) continue;
    Series s{b, {}, {}, backendColour(b)};
    s.markers = true;
    for (const auto& r : t.rows) {
      s.x.push_back(r[x]);
      s.y.push_back(r[col]);
    }
    series.push_back(s);
  }
  if (series.empty()) return false;
  linePlot(path,
           {"Missions delivered on one charge; marks: the cases run", labelOf(axes[0]).axis(),
            "missions per charge [-]"},
           series);
  return true;
}

}  // namespace amr
