// The replay's charts (measured against twin) and its report.html section (report/html_report.h).
#pragma once

#include <cmath>
#include <string>
#include <vector>

#include "output/output_dir.h"
#include "replay/replay_score.h"
#include "report/figures.h"

namespace amr {

// What the charts draw, gathered segment by segment: each segment's mean yaw rate, measured and
// by each backend, and the segment that turned fastest, whole.
struct ReplayChartData {
  std::vector<std::string> backends;                    // ideal differential drive first
  std::vector<double> measured_mean_yaw_rate;           // [rad/s] a segment each
  std::vector<std::vector<double>> twin_mean_yaw_rate;  // [backend][segment]
  LogSegment fastest;
  std::vector<ReplayTrace> fastest_traces;  // [backend]

  void add(const LogSegment& seg, const ReplayTrace& ideal, const std::vector<BackendId>& ids,
           const std::vector<ReplayTrace>& traces) {
    const size_t last = seg.size() - 1;
    const bool pose = seg.yaw_rad.size() == seg.size();
    if (!pose || ideal.t_s.empty()) return;  // the charts draw yaw against the pose's
    const double T = seg.t_s[last] - seg.t_s[0];
    const auto mean = [&](const std::vector<double>& yaw) { return (yaw[last] - yaw[0]) / T; };
    if (backends.empty()) {
      backends.push_back("ideal diff drive");
      for (const BackendId& b : ids) backends.push_back(b.name());
      twin_mean_yaw_rate.resize(backends.size());
    }
    measured_mean_yaw_rate.push_back(mean(seg.yaw_rad));
    twin_mean_yaw_rate[0].push_back(mean(ideal.yaw_rad));
    for (size_t b = 0; b < traces.size(); ++b)
      twin_mean_yaw_rate[b + 1].push_back(mean(traces[b].yaw_rad));
    if (fastest.t_s.empty() || std::abs(measured_mean_yaw_rate.back()) >
                                   std::abs((fastest.yaw_rad.back() - fastest.yaw_rad.front()) /
                                            (fastest.t_s.back() - fastest.t_s.front()))) {
      fastest = seg;
      fastest_traces = {ideal};
      fastest_traces.insert(fastest_traces.end(), traces.begin(), traces.end());
    }
  }
};

// Writes mean_yaw_rate.png (twin against measured, a point a segment) and, for the fastest
// turning segment, yaw_rate.png and path.png; returns them with their captions. Pictures only.
std::vector<Figure> writeReplayCharts(const ReplayChartData& d, const OutputDir& out);

// A row of the report's table: a backend's (or the reference's) score.
struct ReplayRow {
  std::string label;
  const ReplayScore& score;
};

}  // namespace amr
