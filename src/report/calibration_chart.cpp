#include "replay/replay_score.h"
#include "report/calibration_report.h"
#include "report/plot.h"

namespace amr {

std::vector<Figure> writeCalibrationCharts(const CalibrationReport& r, const LogSegment& seg,
                                           const ReplayTrace& before, const ReplayTrace& after,
                                           const OutputDir& out) {
  std::vector<Figure> figs;
  std::vector<std::string> names;
  BarGroup b{"at the scenario's values", {}, {127, 127, 127}},
      a{"fitted", {}, backendColour("analytic:extended")};
  for (const CalibrationResidualRow& q : r.residuals) {
    names.push_back(q.quantity);
    b.values.push_back(q.before / q.noise);
    a.values.push_back(q.after / q.noise);
  }
  if (!names.empty()) {
    barPlot(
        out.path("residuals.png"),
        {"RMS residual per quantity, in its noise scale (1: the noise)", "", "RMS / noise scale"},
        names, {b, a});
    figs.push_back({"residuals.png",
                    "Each compared quantity's RMS residual over the fitted segments, before and "
                    "after the fit, divided by its stated noise scale"});
  }
  const bool pose = seg.size() > 1 && seg.yaw_rad.size() == seg.size() &&
                    before.yaw_rad.size() == seg.size() && after.yaw_rad.size() == seg.size();
  if (!pose) return figs;
  const Eigen::Vector3i measured{0, 0, 0};
  const bool rate = seg.yaw_rate_rad_s.size() == seg.size();
  std::vector<double> t_mid;
  for (size_t i = 1; i < seg.size(); ++i) t_mid.push_back(0.5 * (seg.t_s[i] + seg.t_s[i - 1]));
  const std::vector<double>& tw = rate ? seg.t_s : t_mid;
  const auto yaw = [&](const ReplayTrace& t) {
    return ReplayScore::yawRate(t.t_s, t.yaw_rate_rad_s, t.yaw_rad, rate);
  };
  const std::string which = "segment " + std::to_string(seg.id) +
                            " (a fast turn: the 90th percentile of the mean yaw rates)";
  linePlot(out.path("yaw_rate.png"), {"Yaw rate, " + which, "t [s]", "yaw rate [rad/s]"},
           {{"measured", tw, ReplayScore::yawRate(seg.t_s, seg.yaw_rate_rad_s, seg.yaw_rad, rate),
             measured, 2.0, false},
            {"twin, scenario's values", tw, yaw(before), b.rgb, 1.5, true},
            {"twin, fitted values", tw, yaw(after), a.rgb, 1.5, false}});
  PlotFrame xy{"Path, " + which, "x [m]", "y [m]"};
  xy.equal_aspect = true;
  linePlot(out.path("path.png"), xy,
           {{"measured", seg.x_m, seg.y_m, measured, 2.0, false},
            {"twin, scenario's values", before.x_m, before.y_m, b.rgb, 1.5, true},
            {"twin, fitted values", after.x_m, after.y_m, a.rgb, 1.5, false}});
  figs.push_back({"yaw_rate.png", "Yaw rate over the " + which + ": measured and the twin"});
  figs.push_back({"path.png", "Path over the " + which + ", in the log's frame"});
  return figs;
}

}  // namespace amr
