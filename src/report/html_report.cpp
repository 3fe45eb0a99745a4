#include "report/html_report.h"

#include <cstdio>
#include <sstream>

#include "render/scene.h"
#include "report/calibration_report.h"
#include "report/plot.h"
#include "report/run_answer.h"
#include "report/run_writer.h"
#include "report/summary_json.h"

namespace amr {
namespace {

std::string esc(const std::string& s) {
  std::string o;
  for (char c : s) {
    switch (c) {
      case '&':
        o += "&amp;";
        break;
      case '<':
        o += "&lt;";
        break;
      case '>':
        o += "&gt;";
        break;
      case '"':
        o += "&quot;";
        break;
      default:
        o += c;
    }
  }
  return o;
}

std::string num(double x, const char* fmt) {
  char b[64];
  std::snprintf(b, sizeof b, fmt, x);
  return b;
}

void figureGrid(std::ostringstream& h, const std::vector<Figure>& figs, const char* cls) {
  h << "<div class=\"" << cls << "\">\n";
  for (const auto& f : figs)
    h << "<figure><a href=\"" << esc(f.file) << "\"><img src=\"" << esc(f.file) << "\" alt=\""
      << esc(f.caption) << "\" loading=\"lazy\"></a><figcaption>" << esc(f.caption)
      << "</figcaption></figure>\n";
  h << "</div>\n";
}

// The run's video, playable offline: <video> with the poster frame, the file by relative path.
void videoFigure(std::ostringstream& h, const VideoFigure& v) {
  h << "<figure class=\"video\"><video controls preload=\"metadata\" poster=\"" << esc(v.poster)
    << "\"><source src=\"" << esc(v.file) << "\" type=\"" << esc(v.mime) << "\"><a href=\""
    << esc(v.file) << "\">" << esc(v.file) << "</a></video><figcaption>" << esc(v.caption)
    << "</figcaption></figure>\n";
}

const char* kStyle =
    R"(body{font-family:system-ui,-apple-system,'DejaVu Sans',sans-serif;margin:2em auto;max-width:1250px;color:#222;padding:0 1em}
h1{font-size:1.6em}h2{border-bottom:1px solid #ccc;padding-bottom:.2em;margin-top:2em}
table{border-collapse:collapse;font-size:.8em;margin:1em 0;max-width:100%}td,th{border:1px solid #ccc;padding:.25em .35em;text-align:right}
th{background:#f2f4f7}td:first-child,td:nth-child(2),th:first-child{text-align:left}
tr.best td{background:#eefaf0}.charts,.snaps{display:grid;gap:1em}.charts{grid-template-columns:repeat(auto-fill,minmax(560px,1fr))}
.snaps{grid-template-columns:repeat(auto-fill,minmax(300px,1fr))}figure{margin:0}img,video{width:100%;border:1px solid #ddd}.video{max-width:960px;margin:1em 0}
figcaption{font-size:.85em;color:#555}.note{color:#555;font-size:.9em}pre{background:#f6f8fa;padding:1em;overflow:auto;font-size:.8em}
.headline{font-size:1.05em;margin:.4em 0}.sat{color:#b00;font-weight:bold}.key{margin-right:1em;white-space:nowrap}.key span{display:inline-block;width:1.6em;height:.4em;margin:0 .3em .15em 0;vertical-align:middle})";

// A name that may wrap after its '_' and ':' (a table cell narrower than "square_rounded_corners").
std::string breakable(const std::string& name) {
  std::string s;
  for (char c : esc(name)) {
    s += c;
    if (c == '_' || c == ':') s += "<wbr>";
  }
  return s;
}

// What the snapshots' lines and marks are, in the renderer's colours, and their scale: the floor's
// checker squares (render/scene.h).
void snapshotKey(std::ostringstream& h, const ScenarioRun& run) {
  const auto swatch = [&h](const Eigen::Vector3i& c, const std::string& what) {
    char css[32];
    std::snprintf(css, sizeof css, "#%02x%02x%02x", c[0], c[1], c[2]);
    h << "<span class=\"key\"><span style=\"background:" << css << "\"></span>" << esc(what)
      << "</span>";
  };
  h << "<p class=\"note\">Snapshots: ";
  swatch(backendColour("command"), "commanded path");
  for (const auto& r : run.results) swatch(backendColour(r.backend), r.backend);
  swatch((Eigen::Vector3d(kWaypointRgb[0], kWaypointRgb[1], kWaypointRgb[2]) * 255)
             .array()
             .round()
             .cast<int>(),
         "waypoints");
  h << " Scale: the floor's squares are " << num(kFloorTile_m, "%.2f") << " m a side.</p>\n";
}

// The page's head, its style and its title as the first heading.
void pageHead(std::ostringstream& h, const std::string& title) {
  h << "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>" << esc(title)
    << "</title>\n<style>" << kStyle << "</style></head><body>\n<h1>" << esc(title) << "</h1>\n";
}

// The motor sizing cases, and every warning of the scenario's runs (results/run_verdict.h).
void verdictSection(std::ostringstream& h, const ScenarioRun& run) {
  const MotorSizing& sz = run.sizing;
  h << "<table><tr><th>motor sizing at " << num(sz.supply_V, "%.3g")
    << " V (per motor)</th><th>torque needed [N&middot;m]</th><th>at speed [rad/s]</th><th>torque "
       "available [N&middot;m]</th><th></th></tr>\n";
  for (const auto& c : sz.cases)
    h << "<tr><td>" << esc(sizingCaseName(c.kind)) << "</td><td>" << num(c.torque_needed_Nm, "%.3f")
      << "</td><td>" << num(c.speed_needed_rad_s, "%.2f") << "</td><td>"
      << num(c.torque_available_Nm, "%.3f") << "</td><td>"
      << (c.ok ? "ok" : "<span class=\"sat\">undersized</span>") << "</td></tr>\n";
  h << "</table>\n";
  auto list = [&h](const std::vector<ScenarioWarning>& ws) {
    for (const auto& w : ws)
      h << "<li>" << esc(w.backend) << " " << esc(w.warning.kind) << ": " << esc(w.warning.message)
        << "</li>\n";
  };
  const std::vector<ScenarioWarning> notes = run.notes(), warnings = run.warnings();
  if (!notes.empty()) {
    h << "<p>Notes (not failures):</p>\n<ul>\n";
    list(notes);
    h << "</ul>\n";
  }
  if (warnings.empty()) return;
  h << "<p class=\"sat\">The run did not do what was asked:</p>\n<ul class=\"sat\">\n";
  list(warnings);
  h << "</ul>\n";
}

}  // namespace

std::string ledgerTable(const std::vector<BackendResult>& results) {
  std::ostringstream h;
  h << "<table><tr><th>ledger [J]</th>";
  for (const auto& r : results) h << "<th>" << esc(r.backend) << "</th>";
  h << "</tr>\n";
  auto row = [&](const std::string& label, double EnergyLedger::*field) {
    h << "<tr><td>" << label << "</td>";
    for (const auto& r : results) h << "<td>" << num(r.ledger.*field, "%.4f") << "</td>";
    h << "</tr>\n";
  };
  bool battery = false;
  for (const auto& r : results) battery = battery || r.battery.present;
  if (battery) {  // the cells' energy, down to what reaches the motors
    row("chemical energy from the cells", &EnergyLedger::battery_chemical_J);
    for (const auto& sink : kBatterySinks) row(std::string("&minus; ") + sink.label, sink.field);
    row("&minus; electrical input (below)", &EnergyLedger::electrical_input_J);
    h << "<tr><td>= battery residual</td>";
    for (const auto& r : results)
      h << "<td>" << num(r.ledger.batteryResidual_J(), "%.4f") << "</td>";
    h << "</tr>\n";
  }
  row("electrical input", &EnergyLedger::electrical_input_J);
  for (const auto& sink : kLedgerSinks) row(std::string("&minus; ") + sink.label, sink.field);
  h << "<tr><td>= residual</td>";
  for (const auto& r : results) h << "<td>" << num(r.ledger.residual_J(), "%.4f") << "</td>";
  h << "</tr>\n";
  row("(wheel work at the axles)", &EnergyLedger::wheel_work_J);
  row("(regenerated into the bus)", &EnergyLedger::regenerated_J);
  h << "</table>\n";
  return h.str();
}

std::string htmlReport(const std::string& title, const std::vector<ReportSection>& sections,
                       const std::vector<Figure>& comparison) {
  std::ostringstream h;
  pageHead(h, title);
  std::vector<const ScenarioRun*> runs;
  for (const ReportSection& s : sections) runs.push_back(s.run);
  h << "<h2>The answer</h2>\n";
  for (const std::string& line : runAnswer(runs).lines)
    h << "<p class=\"headline\">" << esc(line) << "</p>\n";
  h << "<p class=\"note\">Each experiment runs the same commanded profile through the same wheel "
       "controllers and "
       "motor models into three plants: the paper's equations as written "
       "(<code>analytic:paper</code>), the "
       "extended lumped model (<code>analytic:extended</code>) and Bullet contact physics "
       "(<code>physics</code>; "
       "<code>physics:tracked</code> adds pose tracking). Charge and energy are drawn from the "
       "battery through an "
       "ideal PWM driver. The paper's own figure is <code>paper A&middot;s</code>: "
       "&int;(|&tau;<sub>l</sub>|+|&tau;"
       "<sub>r</sub>|)dt divided by its torque constant (each experiment below names the one it "
       "used).</p>\n";
  h << "<h2>Comparison</h2>\n<table><tr><th>experiment</th><th>backend</th><th>time "
       "[s]</th><th>distance [m]</th>"
       "<th>peak motor current [A]</th><th>charge [mAh]</th><th>energy [Wh]</th><th>regenerated "
       "[Wh]</th>"
       "<th>paper &int;|&tau;| [N&middot;m&middot;s]</th><th>paper A&middot;s</th><th>final pose "
       "error [mm]</th>"
       "<th>path RMS [mm]</th><th>ledger residual</th><th>motor limits</th><th>verdict</th></tr>\n";
  for (const auto& s : sections)
    for (const auto& r : s.run->results) {
      h << "<tr><td>" << breakable(s.run->scenario->run.name) << "</td><td>" << breakable(r.backend)
        << "</td><td>" << num(r.duration_s, "%.2f") << "</td><td>" << num(r.distance_m, "%.3f")
        << "</td><td>" << num(r.peak_motor_current_A, "%.3f") << "</td><td>"
        << num(r.charge_Ah * 1e3, "%.3f") << "</td><td>" << num(r.energy_Wh, "%.4f") << "</td><td>"
        << num(r.regenerated_Wh, "%.4f") << "</td><td>"
        << num(r.paper_integrated_torque_Nms, "%.3f") << "</td><td>"
        << num(r.paper_current_figure_As, "%.2f") << "</td><td>"
        << num(r.final_pose_error_m * 1e3, "%.1f") << "</td><td>"
        << num(r.path_deviation_rms_m * 1e3, "%.1f") << "</td><td>"
        << num(r.ledger.residualFraction(), "%.1e") << "</td><td>"
        << (r.saturation.empty() ? "within" : "<span class=\"sat\">saturated</span>") << "</td><td>"
        << (r.warnings.empty()
                ? std::string("as asked")
                : "<span class=\"sat\">" + std::to_string(r.warnings.size()) + " warning(s)</span>")
        << "</td></tr>\n";
    }
  h << "</table>\n";
  if (!comparison.empty()) figureGrid(h, comparison, "charts");

  for (const auto& s : sections) {
    const Scenario& sc = *s.run->scenario;
    h << "<h2 id=\"" << esc(sc.run.name) << "\">" << esc(sc.run.name) << "</h2>\n<p class=\"note\">"
      << esc(shownPath(sc.source, s.paths_from)) << ": strategy <b>"
      << strategyName(sc.route.strategy) << "</b>, v<sub>max</sub> "
      << num(sc.limits.v_max_m_s, "%.2f") << " m/s, &omega;<sub>max</sub> "
      << num(sc.limits.w_max_rad_s, "%.2f") << " rad/s, " << sc.route.waypoints_m.size()
      << " waypoints; the paper's A&middot;s figure with its torque constant "
      << num(sc.run.paper_torque_constant_Nm_per_A, "%.3f") << " N&middot;m/A.</p>\n";
    h << ledgerTable(s.run->results);
    if (!s.run->differences.empty()) {
      h << "<table><tr><th>contact physics against</th><th>charge</th><th>energy</th><th>peak "
           "motor current [A]</th>"
           "<th>paper &int;|&tau;|</th><th>final poses apart [mm]</th></tr>\n";
      for (const BackendDifference& d : s.run->differences)
        h << "<tr><td>" << esc(d.of.name() + " vs " + d.against.name()) << "</td><td>"
          << num(100 * d.charge_relative, "%+.1f %%") << "</td><td>"
          << num(100 * d.energy_relative, "%+.1f %%") << "</td><td>"
          << num(d.peak_motor_current_A, "%+.3f") << "</td><td>"
          << num(100 * d.paper_integrated_torque_relative, "%+.1f %%") << "</td><td>"
          << num(1e3 * d.final_pose_distance_m, "%.1f") << "</td></tr>\n";
      h << "</table>\n";
    }
    if (s.run->feasibility) {
      const Feasibility& f = *s.run->feasibility;
      h << "<p><b>Motor limits.</b> As given, the extended model "
        << (f.saturates_as_given ? "<span class=\"sat\">saturates a motor</span>"
                                 : "stays within the motors' limits")
        << ". ";
      if (f.max_scale > 0) {
        const MotionLimits& l = f.limits_at_max;
        h << (f.bounded ? "The fastest limits the motors can follow" : "No saturation even at")
          << ": " << num(f.max_scale, "%.2f") << "&times; the scenario's, v<sub>max</sub> "
          << num(l.v_max_m_s, "%.2f") << " m/s, a<sub>max</sub> " << num(l.a_max_m_s2, "%.2f")
          << " m/s&sup2;, &omega;<sub>max</sub> " << num(l.w_max_rad_s, "%.2f")
          << " rad/s, &alpha;<sub>max</sub> " << num(l.alpha_max_rad_s2, "%.2f")
          << " rad/s&sup2;; contact physics there "
          << (f.physics_saturates_at_max ? "saturates" : "does not saturate") << ".";
      }
      h << "</p>\n";
    }
    verdictSection(h, *s.run);
    for (const auto& r : s.run->results)
      if (r.battery.present) {
        const BatteryReport& B = r.battery;
        h << "<p>" << esc(r.backend) << ": " << esc(B.model) << ", SoC "
          << num(100 * B.soc_start, "%.1f") << " % &rarr; " << num(100 * B.soc_end, "%.1f")
          << " %, terminal voltage " << num(B.voltage_start_V, "%.2f") << " &rarr; "
          << num(B.voltage_end_V, "%.2f") << " V (lowest " << num(B.min_voltage_V, "%.2f")
          << " V); " << B.missions_completed << " mission(s) delivered";
        if (B.emptied)
          h << "; <span class=\"sat\">empty</span> after " << num(B.time_to_empty_s / 3600, "%.2f")
            << " h";
        h << ".</p>\n";
      }
    figureGrid(h, s.charts, "charts");
    if (!s.snapshots.empty()) snapshotKey(h, *s.run);
    if (s.video) videoFigure(h, *s.video);
    figureGrid(h, s.snapshots, "snaps");
    h << "<details><summary>Resolved parameters</summary><pre>"
      << esc(paramsJson(*s.run->scenario, s.paths_from).dump(2)) << "</pre></details>\n";
  }
  h << "</body></html>\n";
  return h.str();
}

std::string replayReportHtml(const std::string& title, const std::vector<ReplayRow>& rows,
                             const std::vector<std::string>& compared,
                             const std::vector<std::string>& not_compared,
                             const std::vector<Figure>& charts,
                             const std::vector<std::string>& warnings) {
  std::ostringstream h;
  pageHead(h, title);
  h << "<h2>Replay of a measured log</h2>\n";
  for (const std::string& w : warnings)
    h << "<p class=\"warning\"><b>Warning:</b> " << esc(w) << "</p>\n";
  h << "<p class=\"note\">Each segment starts from the log's "
       "first pose and wheel speeds; the twin's wheels follow the log through the wheel-speed "
       "controllers and motors. Ideal differential drive is R&middot;(&omega;<sub>r</sub>&minus;"
       "&omega;<sub>l</sub>)/B on the measured wheel speeds. RMS errors, twin minus measured "
       "(replay.json has every segment's).</p>\n<table><tr><th>twin</th>";
  for (const std::string& q : compared) h << "<th>" << esc(q) << "</th>";
  h << "</tr>\n";
  for (const ReplayRow& r : rows) {
    h << "<tr><td>" << esc(r.label) << "</td>";
    for (const std::string& q : compared) {
      const auto f = r.score.quantities().find(q);
      h << "<td>" << (f == r.score.quantities().end() ? "&ndash;" : num(f->second.rms(), "%.4g"))
        << "</td>";
    }
    h << "</tr>\n";
  }
  h << "</table>\n<p class=\"note\">Not in the log, not compared: ";
  for (size_t i = 0; i < not_compared.size(); ++i)
    h << (i ? ", " : "") << "<code>" << esc(not_compared[i]) << "</code>";
  h << ".</p>\n";
  figureGrid(h, charts, "charts");
  h << "</body></html>\n";
  return h.str();
}

std::string calibrationReportHtml(const CalibrationReport& r, const std::vector<Figure>& charts) {
  std::ostringstream h;
  pageHead(h, r.title);
  h << "<h2>Calibration: <code>" << esc(r.verdict) << "</code></h2>\n<p>" << esc(r.summary)
    << "</p>\n";
  for (const std::string& w : r.warnings)
    h << "<p class=\"warning\"><b>Warning:</b> " << esc(w) << "</p>\n";
  h << "<h3>Parameters</h3>\n<table><tr><th>parameter</th><th>unit</th><th>scenario</th>"
       "<th>fitted</th><th>standard error</th><th>status</th></tr>\n";
  for (const CalibrationParamRow& p : r.params) {
    h << "<tr><td><code>" << esc(p.name) << "</code></td><td>" << esc(p.unit) << "</td><td>"
      << num(p.scenario_value, "%.6g") << "</td>";
    if (p.has_value)
      h << "<td>" << num(p.value, "%.6g") << "</td><td>" << num(p.std_error, "%.2g") << "</td>";
    else
      h << "<td>&ndash;</td><td>&ndash;</td>";
    h << "<td>" << esc(p.status) << "</td></tr>\n";
  }
  h << "</table>\n<h3>Residuals per quantity (fitted segments)</h3>\n<table><tr><th>quantity"
       "</th><th>unit</th><th>noise scale</th><th>samples</th><th>RMS before</th><th>RMS after"
       "</th></tr>\n";
  for (const CalibrationResidualRow& q : r.residuals)
    h << "<tr><td><code>" << esc(q.quantity) << "</code></td><td>" << esc(q.unit) << "</td><td>"
      << num(q.noise, "%.3g") << "</td><td>" << q.samples << "</td><td>" << num(q.before, "%.4g")
      << "</td><td>" << num(q.after, "%.4g") << "</td></tr>\n";
  h << "</table>\n<h3>The twins against the log</h3>\n<p class=\"note\">RMS over segments of "
       "each segment's mean yaw rate error and end position error, and the yaw rate's over "
       "samples; the physics rows on a seeded sample of the segments (calibration.json says "
       "which).</p>\n<table><tr><th>segments</th><th>twin</th><th>yaw rate RMS [rad/s]</th>"
       "<th>mean yaw rate RMS [rad/s]</th><th>end position RMS [m]</th></tr>\n";
  for (const CalibrationCheckRow& c : r.checks)
    h << "<tr><td>" << esc(c.segments) << "</td><td>" << esc(c.twin) << "</td><td>"
      << num(c.yaw_rate_rad_s, "%.4g") << "</td><td>" << num(c.mean_yaw_rate_rad_s, "%.4g")
      << "</td><td>" << num(c.end_position_m, "%.4g") << "</td></tr>\n";
  h << "</table>\n";
  figureGrid(h, charts, "charts");
  h << "</body></html>\n";
  return h.str();
}

}  // namespace amr
