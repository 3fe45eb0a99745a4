// What `amrtwin calibrate` writes besides calibration.json: report.html with the parameter table,
// the residuals per quantity before and after, the twins' errors on the fitted and held-out
// segments, and charts of the log against the twin before and after the fit.
#pragma once

#include <string>
#include <vector>

#include "io/drive_log.h"
#include "output/output_dir.h"
#include "replay/replay.h"
#include "report/figures.h"

namespace amr {

struct CalibrationParamRow {
  std::string name, unit;
  double scenario_value = 0;
  bool has_value = false;  // a result: identifiable and not at a bound
  double value = 0, std_error = 0;
  std::string status;  // "fitted", or why there is no value ("at its lower bound 0.01", ...)
};

struct CalibrationResidualRow {
  std::string quantity, unit;
  double noise = 0, before = 0, after = 0;  // [unit] the noise scale and the RMS residuals
  long samples = 0;
};

// A row of the check table: a twin's RMS errors on a set of segments (NaN: not measured).
struct CalibrationCheckRow {
  std::string segments, twin;
  double yaw_rate_rad_s = 0, mean_yaw_rate_rad_s = 0, end_position_m = 0;
};

struct CalibrationReport {
  std::string title, verdict, summary;  // summary: the terminal's verdict line
  std::vector<std::string> warnings;
  std::vector<CalibrationParamRow> params;
  std::vector<CalibrationResidualRow> residuals;
  std::vector<CalibrationCheckRow> checks;
};

// The check table as the terminal prints it (fixed-width text, a line a row).
std::string checkTableText(const std::vector<CalibrationCheckRow>& rows);

// residuals.png (each quantity's RMS residual before and after, in noise units) and, for one
// segment, yaw_rate.png and path.png (a fast turn): the log, the twin at the scenario's values and
// at the fitted ones. `seg` without a pose: the residual chart only. Pictures only.
std::vector<Figure> writeCalibrationCharts(const CalibrationReport& r, const LogSegment& seg,
                                           const ReplayTrace& before, const ReplayTrace& after,
                                           const OutputDir& out);

// report.html (report/html_report.cpp).
std::string calibrationReportHtml(const CalibrationReport& r, const std::vector<Figure>& charts);

}  // namespace amr
