#include "calibrate/log_windows.h"

#include <algorithm>

namespace amr {

namespace {

// Samples [from, to) of every series the segment has.
LogSegment slice(const LogSegment& s, size_t from, size_t to) {
  LogSegment w;
  w.source = s.source;
  w.first_line = s.first_line + long(from);
  const auto cut = [&](const std::vector<double>& in, std::vector<double>& out) {
    if (!in.empty()) out.assign(in.begin() + long(from), in.begin() + long(to));
  };
  for (auto series : {&LogSegment::t_s,
                      &LogSegment::wheel_left_rad_s,
                      &LogSegment::wheel_right_rad_s,
                      &LogSegment::wheel_fl_rad_s,
                      &LogSegment::wheel_fr_rad_s,
                      &LogSegment::wheel_rl_rad_s,
                      &LogSegment::wheel_rr_rad_s,
                      &LogSegment::cmd_left_rad_s,
                      &LogSegment::cmd_right_rad_s,
                      &LogSegment::x_m,
                      &LogSegment::y_m,
                      &LogSegment::yaw_rad,
                      &LogSegment::vx_m_s,
                      &LogSegment::vy_m_s,
                      &LogSegment::yaw_rate_rad_s,
                      &LogSegment::current_left_A,
                      &LogSegment::current_right_A,
                      &LogSegment::voltage_left_V,
                      &LogSegment::voltage_right_V,
                      &LogSegment::battery_V,
                      &LogSegment::battery_A})
    cut(s.*series, w.*series);
  return w;
}

}  // namespace

std::vector<LogSegment> cutWindows(const std::vector<LogSegment>& segments, double window_s) {
  if (!(window_s > 0)) return segments;
  std::vector<LogSegment> out;
  for (const LogSegment& s : segments) {
    const size_t n = s.size();
    size_t from = 0;
    while (from < n) {
      // The first sample at or past a window's length from this window's start (two samples at
      // least: a replay's shortest segment); the rest of the segment when what would be left is
      // under half a window or two samples.
      size_t to = std::min(n, from + 2);
      while (to < n && s.t_s[to] - s.t_s[from] < window_s) ++to;
      if (to + 2 > n || s.t_s[n - 1] - s.t_s[to] < 0.5 * window_s) to = n;
      out.push_back(slice(s, from, to));
      from = to;
    }
  }
  for (size_t i = 0; i < out.size(); ++i) out[i].id = long(i);
  return out;
}

}  // namespace amr
