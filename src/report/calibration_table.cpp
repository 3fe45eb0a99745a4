#include <cstdio>

#include "report/calibration_report.h"

namespace amr {

std::string checkTableText(const std::vector<CalibrationCheckRow>& rows) {
  std::string s;
  char line[200];
  std::snprintf(line, sizeof line, "%-22s %-24s %13s %13s %13s\n", "segments", "twin",
                "yaw rate RMS", "mean yaw rate", "end position");
  s += line;
  std::snprintf(line, sizeof line, "%-22s %-24s %13s %13s %13s\n", "", "", "[rad/s]", "RMS [rad/s]",
                "RMS [m]");
  s += line;
  for (const CalibrationCheckRow& r : rows) {
    std::snprintf(line, sizeof line, "%-22s %-24s %13.4f %13.4f %13.4f\n", r.segments.c_str(),
                  r.twin.c_str(), r.yaw_rate_rad_s, r.mean_yaw_rate_rad_s, r.end_position_m);
    s += line;
  }
  return s;
}

}  // namespace amr
