#include "cli/replay_command.h"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>

#include "cli/log_flags.h"
#include "common/input_error.h"
#include "io/csv_format.h"
#include "io/drive_log.h"
#include "output/output_dir.h"
#include "replay/replay_score.h"
#include "report/html_report.h"
#include "report/picture_support.h"
#include "report/replay_report.h"
#include "scenario/scenario.h"

namespace amr::cli {

struct ReplayArgs {
  std::string scenario;
  std::vector<std::string> logs;
  std::string out = "replay";
  std::string backend = "both";
  std::string input = "wheels";
  bool strict = false;
  LogFlags log;
  LoadOptions load;
};

namespace {

ReplayArgs args;

std::vector<BackendId> backends(const std::string& which) {
  std::vector<BackendId> b;
  if (which != "physics")
    for (Variant v : {Variant::Extended, Variant::Paper})
      b.push_back({BackendId::Engine::Analytic, v, false});
  if (which != "analytic") b.push_back({BackendId::Engine::Physics, Variant::Extended, false});
  return b;
}

// One long-form row a sample: the backend's trace, or the log itself ("measured"); an empty cell
// where a series is absent.
void writeRows(std::ostream& out, long segment, const std::string& backend,
               const std::vector<const std::vector<double>*>& cols, size_t n) {
  std::string line;
  for (size_t i = 0; i < n; ++i) {
    line = std::to_string(segment);
    char buf[32];
    line += ',';
    line += formatCsvNumber(buf, (*cols[0])[i]);
    line += ',' + backend;
    for (size_t c = 1; c < cols.size(); ++c) {
      line += ',';
      if (cols[c]->size() == n) line += formatCsvNumber(buf, (*cols[c])[i]);
    }
    out << line << '\n';
  }
}

// The series replay.csv holds after its segment, t_s and backend: a trace's, or the log's own
// (the same names).
template <class Series>
std::vector<const std::vector<double>*> columnsOf(const Series& s) {
  return {&s.t_s,
          &s.x_m,
          &s.y_m,
          &s.yaw_rad,
          &s.vx_m_s,
          &s.vy_m_s,
          &s.yaw_rate_rad_s,
          &s.current_left_A,
          &s.current_right_A,
          &s.voltage_left_V,
          &s.voltage_right_V,
          &s.battery_V,
          &s.battery_A};
}
constexpr const char* kCsvHeader =
    "segment,t_s,backend,x_m,y_m,yaw_rad,vx_m_s,vy_m_s,yaw_rate_rad_s,current_left_A,"
    "current_right_A,voltage_left_V,voltage_right_V,battery_V,battery_A\n";

nlohmann::json number(double x) { return std::isfinite(x) ? nlohmann::json(x) : nlohmann::json(); }

nlohmann::json scoreJson(const ReplayScore& s, long saturated) {
  nlohmann::json q = nlohmann::json::object();
  for (const auto& [name, sum] : s.quantities())
    q[name] = {{"rms", number(sum.rms())}, {"samples", sum.n}};
  nlohmann::json segs = nlohmann::json::array();
  for (const SegmentScore& g : s.segments())
    segs.push_back({{"segment", g.id},
                    {"duration_s", g.duration_s},
                    {"yaw_rate_rms_rad_s", number(g.yaw_rate_rms_rad_s)},
                    {"mean_yaw_rate_measured_rad_s", number(g.mean_yaw_rate_measured_rad_s)},
                    {"mean_yaw_rate_twin_rad_s", number(g.mean_yaw_rate_twin_rad_s)},
                    {"end_position_error_m", number(g.end_position_error_m)},
                    {"end_heading_error_rad", number(g.end_heading_error_rad)}});
  nlohmann::json j = {{"rms_error", q}, {"segments", segs}};
  j["segments_at_motor_limits"] = saturated;
  return j;
}

void progress(bool on, size_t done, long skipped) {
  if (on) std::fprintf(stderr, "\rreplay: %zu segments replayed, %ld too short", done, skipped);
}

int runReplay(const std::string& command) {
  const ReplayArgs& a = args;
  const Scenario sc = loadScenario(a.scenario, a.load);
  const RunConfig& cfg = sc.run;
  const LogReadOptions o = logReadOptions(a.log, cfg);
  const double R = cfg.robot.wheel_radius_m, B = cfg.robot.track_m;
  const ReplayInput input = a.input == "commands" ? ReplayInput::Commands : ReplayInput::Wheels;
  const std::vector<BackendId> ids = backends(a.backend);

  std::vector<std::string> inputs = inputFiles(sc);
  inputs.insert(inputs.end(), a.logs.begin(), a.logs.end());
  const OutputTarget target{a.out, inputs, command};
  checkFolderTarget(target);  // before the work: a refusal costs nothing
  OutputDir out(target);
  std::ofstream csv(out.path("replay.csv"), std::ios::binary);
  if (!csv) throw std::runtime_error(cannotWrite(out.path("replay.csv")));
  csv << kCsvHeader;

  std::vector<ReplayScore> scores(ids.size());
  ReplayScore ideal;
  std::vector<long> saturated(ids.size(), 0);  // segments a motor reached a limit in
  std::vector<std::string> measured_any;
  ReplayChartData chart;
  long too_short = 0;
  size_t done = 0;
  const bool terminal = ::isatty(2);
  DriveLog log;
  std::fprintf(stderr, "replay: %s on %zu log file(s), %zu backends\n", cfg.name.c_str(),
               a.logs.size(), ids.size());
  streamDriveLog(a.logs, o, log, [&](LogSegment&& seg) {
    if (seg.size() < 2) {
      ++too_short;
      return;
    }
    for (const std::string& q : measuredQuantities(seg))
      if (std::find(measured_any.begin(), measured_any.end(), q) == measured_any.end())
        measured_any.push_back(q);
    writeRows(csv, seg.id, "measured", columnsOf(seg), seg.size());
    const bool wheels = seg.wheel_left_rad_s.size() == seg.size();
    ReplayTrace reference;
    if (wheels) {
      reference = idealDiffDrive(seg, R, B);
      ideal.add(seg, reference);
      writeRows(csv, seg.id, "ideal_diff_drive", columnsOf(reference), seg.size());
    }
    std::vector<ReplayTrace> traces;
    for (size_t b = 0; b < ids.size(); ++b) {
      traces.push_back(replaySegment(cfg, seg, ids[b], input));
      scores[b].add(seg, traces.back());
      saturated[b] += traces.back().saturated;
      writeRows(csv, seg.id, ids[b].name(), columnsOf(traces.back()), seg.size());
    }
    chart.add(seg, reference, ids, traces);
    progress(terminal, ++done, too_short);
  });
  if (terminal) std::fputc('\n', stderr);
  // What the user must hear: wheel speeds in another unit, a motor saturated in most segments.
  std::vector<std::string> warnings;
  if (const std::string w = wheelUnitWarning(log, o); !w.empty()) warnings.push_back(w);
  for (size_t b = 0; b < ids.size(); ++b)
    if (const std::string w = saturationWarning(saturated[b], long(done)); !w.empty()) {
      warnings.push_back(ids[b].name() + ": " + w);
    }
  const std::vector<std::string> notes = sensorRateNotes(log, o);
  csv.close();
  if (!csv) throw std::runtime_error(cannotWrite(out.path("replay.csv")));
  if (done == 0)
    throw InputError({a.logs.front(), 0, "t_s"}, "a segment of two or more samples",
                     "none in the log");

  std::vector<std::string> not_compared;
  for (const std::string& q : scoredQuantities())
    if (std::find(measured_any.begin(), measured_any.end(), q) == measured_any.end())
      not_compared.push_back(q);
  nlohmann::json j;
  j["scenario"] = sc.source;
  j["logs"] = log.sources;
  j["input"] = a.input;
  j["segments"] = done;
  j["segments_too_short"] = too_short;
  j["rows_skipped"] = log.rows_skipped;
  j["columns_used"] = log.columns_used;
  j["columns_ignored"] = log.columns_ignored;
  j["warnings"] = warnings;
  addSensorRates(j, log);
  j["segments_cut"] = {
      {"max_rows", o.max_segment_rows}, {"segments", log.segments_cut}, {"pieces", log.pieces}};
  j["quantities_compared"] = measured_any;
  j["quantities_not_compared"] = not_compared;
  j["yaw_rate_from"] = std::find(log.columns_used.begin(), log.columns_used.end(),
                                 "yaw_rate_rad_s") != log.columns_used.end()
                           ? "the log's yaw_rate_rad_s"
                           : "the yaws of log and twin differentiated over the same samples";
  j["ideal_diff_drive"] = scoreJson(ideal, 0);
  j["ideal_diff_drive"].erase("segments_at_motor_limits");  // it has no motors
  j["ideal_diff_drive"]["wheel_radius_m"] = R;
  j["ideal_diff_drive"]["baseline_m"] = B;
  for (size_t b = 0; b < ids.size(); ++b)
    j["backends"][ids[b].name()] = scoreJson(scores[b], saturated[b]);
  writeTextFile(out.path("replay.json"), j.dump(2) + "\n");
  std::vector<ReplayRow> table{{"ideal differential drive", ideal}};
  for (size_t b = 0; b < ids.size(); ++b) table.push_back({ids[b].name(), scores[b]});
  if constexpr (kPicturesBuilt)
    writeTextFile(out.path("report.html"),
                  replayReportHtml("amrtwin replay: " + cfg.name, table, measured_any, not_compared,
                                   writeReplayCharts(chart, out), warnings));
  else
    std::fprintf(stderr, "amrtwin: note: %s: no charts, no report.html\n", kPicturesNotBuilt);
  out.commit();

  std::printf("%-26s %14s %14s %14s\n", "", "yaw rate RMS", "mean yaw rate", "end position");
  std::printf("%-26s %14s %14s %14s\n", "", "[rad/s]", "RMS [rad/s]", "RMS [m]");
  for (const ReplayRow& r : table) {
    const auto rms = [&](const char* q) {
      const auto f = r.score.quantities().find(q);
      return f == r.score.quantities().end() ? NAN : f->second.rms();
    };
    std::printf("%-26s %14.4f %14.4f %14.4f\n", r.label.c_str(), rms("yaw_rate_rad_s"),
                rms("segment_mean_yaw_rate_rad_s"), rms("end_position_m"));
  }
  std::printf("wrote %s/ (replay.csv, replay.json%s)\n", a.out.c_str(),
              kPicturesBuilt ? ", report.html, mean_yaw_rate.png, yaw_rate.png, path.png" : "");
  for (const std::string& n : notes) std::fprintf(stderr, "replay: %s\n", n.c_str());
  if (log.segments_cut > 0)
    std::fprintf(stderr, "replay: %ld segment(s) longer than %zu rows replayed in %ld pieces\n",
                 log.segments_cut, o.max_segment_rows, log.pieces);
  for (const std::string& w : warnings) std::fprintf(stderr, "warning: %s\n", w.c_str());
  return a.strict && !warnings.empty() ? 3 : 0;
}

}  // namespace

Command addReplayCommand(CLI::App& app) {
  CLI::App* r = app.add_subcommand(
      "replay", "replay measured drive logs on a scenario's robot, against the log");
  addLogInputs(r, "scenario file (its robot, motors, floor)", args.scenario, args.logs, args.log,
               args.load);
  r->add_option("--out", args.out, "output folder");
  r->add_option("--backend", args.backend, "analytic (extended and paper), physics or both")
      ->check(CLI::IsMember({"analytic", "physics", "both"}));
  r->add_option("--input", args.input,
                "wheels: the wheels follow the measured speeds; commands: the log's commands")
      ->check(CLI::IsMember({"wheels", "commands"}));
  r->add_flag("--strict", args.strict,
              "exit 3 when the log's wheel speeds are beyond the motor or most segments "
              "saturate a motor");
  return {r, runReplay};
}

}  // namespace amr::cli
