#include "cli/calibrate_command.h"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <random>

#include "calibrate/fit_problem.h"
#include "calibrate/holdout.h"
#include "calibrate/log_windows.h"
#include "cli/log_flags.h"
#include "common/input_error.h"
#include "common/input_limits.h"
#include "common/interrupt.h"
#include "io/csv_format.h"
#include "io/scenario_rewrite.h"
#include "output/output_dir.h"
#include "replay/replay_score.h"
#include "report/calibration_report.h"
#include "report/picture_support.h"
#include "scenario/scenario.h"

namespace amr::cli {

struct CalibrateArgs {
  std::string scenario;
  std::vector<std::string> logs;
  std::string fit;  // NAME,... ; empty: what the log's columns determine
  double holdout = 0;
  double window_s = kDefaultWindow_s;  // [s] the log cut into windows of this (0: its segments)
  std::uint64_t seed = 1;
  int max_iterations = 50;
  std::string out = "calibrate";
  bool strict = false;
  LogFlags log;
  LoadOptions load;
};

namespace {

CalibrateArgs args;

const BackendId kModel{BackendId::Engine::Analytic, Variant::Extended, false};
const BackendId kPhysics{BackendId::Engine::Physics, Variant::Extended, false};

struct Chosen {
  std::vector<const FitParameter*> fit;
  nlohmann::json not_fitted = nlohmann::json::array();  // {name, reason}
};

// --fit's names, or every parameter the log's columns can show; those the scenario cannot take
// or the log cannot show are listed with the reason, not fitted.
Chosen chooseParameters(const Scenario& sc, const DriveLog& log, const std::string& fit) {
  Chosen c;
  const unsigned have = logEvidence(log);
  std::vector<const FitParameter*> asked;
  const InputLocation where{"command line", 0, "--fit"};
  if (fit.empty())
    for (const FitParameter& p : fitParameters()) asked.push_back(&p);
  else
    for (const std::string& name : splitCsvLine(fit)) {
      const FitParameter* p = &fitParameter(name, where);
      if (std::find(asked.begin(), asked.end(), p) != asked.end())
        throw InputError(where, "each parameter once", "'" + name + "' twice");
      const std::string na = notApplicable(sc, *p);
      if (!na.empty()) throw InputError(where, na, "'" + name + "'");
      asked.push_back(p);
    }
  for (const FitParameter* p : asked) {
    std::string reason = notApplicable(sc, *p);
    const std::string missing = missingEvidence(p->needs, have);
    if (reason.empty() && !missing.empty())
      reason = "not identifiable: the log has no " + missing + " (" + p->why + ")";
    if (reason.empty())
      c.fit.push_back(p);
    else
      c.not_fitted.push_back({{"name", p->name()}, {"identifiable", false}, {"reason", reason}});
  }
  return c;
}

// The physics check replays a seeded sample of at most this many segments (before and after):
// a physics replay costs some hundred times the model's, and an hour of log holds thousands of
// segments. The sample's RMS errors are the log's within about 1/sqrt(2·40), 11 %, of themselves
// (the standard error of an RMS over 40 independent segments), enough to see whether the
// calibration carries over to contact physics.
constexpr size_t kPhysicsCheckSegments = 40;

// Progress of a check phase on a terminal, at most every half second.
class PhaseProgress {
 public:
  PhaseProgress(std::string what, size_t total) : what_(std::move(what)), total_(total) {}
  void step(size_t done) {
    if (!terminal_) return;
    const auto now = std::chrono::steady_clock::now();
    if (done != total_ && now - shown_ < std::chrono::milliseconds(500)) return;
    shown_ = now;
    std::fprintf(stderr, "\rcalibrate: %s, %zu of %zu segments%s", what_.c_str(), done, total_,
                 done == total_ ? "\n" : "");
  }

 private:
  std::string what_;
  size_t total_;
  bool terminal_ = ::isatty(2);
  std::chrono::steady_clock::time_point shown_{};
};

// The twin on `segs` scored against the log segment by segment (no trace kept: an hour of log's
// traces would be tens of MB a twin).
// A segment the twin has no solution for (the model's Coulomb solution failing at the fitted
// values) is counted and left out of the score, not the end of the command.
struct TwinScore {
  ReplayScore score;
  size_t no_solution = 0;
  std::string first_error;
};
TwinScore scoreTwin(const RunConfig& cfg, const std::vector<const LogSegment*>& segs,
                    const BackendId& id, const std::string& what) {
  TwinScore t;
  PhaseProgress progress(what, segs.size());
  for (size_t i = 0; i < segs.size(); ++i) {
    throwIfInterrupted();
    try {
      t.score.add(*segs[i], replaySegment(cfg, *segs[i], id, ReplayInput::Wheels));
    } catch (const Interrupted&) {
      throw;
    } catch (const std::exception& e) {
      if (t.no_solution++ == 0) t.first_error = e.what();
    }
    progress.step(i + 1);
  }
  return t;
}

// The held-out figures of the README's table (replay/replay_score.h): the RMS over segments of the
// error of each segment's mean yaw rate and of its end position, and the yaw rate's over samples.
nlohmann::json errorsJson(const ReplayScore& score, size_t segments) {
  nlohmann::json j{{"segments", segments}};
  for (const auto& [name, sum] : score.quantities())
    if (sum.n > 0) j[name + "_rms"] = sum.rms();
  return j;
}

double rmsOf(const ReplayScore& s, const char* q) {
  const auto f = s.quantities().find(q);
  return f == s.quantities().end() || f->second.n == 0 ? NAN : f->second.rms();
}

// A seeded sample of at most kPhysicsCheckSegments of `segs`, in the log's order.
std::vector<const LogSegment*> physicsSample(const std::vector<const LogSegment*>& segs,
                                             std::uint64_t seed) {
  if (segs.size() <= kPhysicsCheckSegments) return segs;
  std::vector<size_t> order(segs.size());
  for (size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::mt19937_64 rng(seed);
  std::shuffle(order.begin(), order.end(), rng);
  order.resize(kPhysicsCheckSegments);
  std::sort(order.begin(), order.end());
  std::vector<const LogSegment*> out;
  for (size_t i : order) out.push_back(segs[i]);
  return out;
}

// The twins on `segs`: ideal differential drive, the model and physics (on a seeded sample),
// before and after; the rows for the terminal's and the report's table too.
nlohmann::json checkJson(const Scenario& sc, const RunConfig& calibrated,
                         const std::vector<LogSegment>& all, bool physics, std::uint64_t seed,
                         const std::string& label, std::vector<CalibrationCheckRow>& rows) {
  std::vector<const LogSegment*> segs;
  for (const LogSegment& s : all) segs.push_back(&s);
  nlohmann::json j;
  ReplayScore ideal;
  for (const LogSegment* s : segs)
    ideal.add(*s, idealDiffDrive(*s, sc.run.robot.wheel_radius_m, sc.run.robot.track_m));
  const auto row = [&](const char* key, const std::string& twin, const TwinScore& t, size_t n) {
    const ReplayScore& score = t.score;
    j[key] = errorsJson(score, n - t.no_solution);
    if (t.no_solution > 0) {
      j[key]["segments_without_solution"] = t.no_solution;
      j[key]["first_failure"] = t.first_error;
    }
    rows.push_back({label + (n < segs.size() ? " (sample of " + std::to_string(n) + ")" : ""), twin,
                    rmsOf(score, "yaw_rate_rad_s"), rmsOf(score, "segment_mean_yaw_rate_rad_s"),
                    rmsOf(score, "end_position_m")});
  };
  row("ideal_diff_drive", "ideal diff drive", TwinScore{ideal, 0, ""}, segs.size());
  row("uncalibrated_model", "model, scenario's values",
      scoreTwin(sc.run, segs, kModel, label + ": model at the scenario's values"), segs.size());
  row("calibrated_model", "model, fitted values",
      scoreTwin(calibrated, segs, kModel, label + ": model at the fitted values"), segs.size());
  if (physics) {
    const std::vector<const LogSegment*> sample = physicsSample(segs, seed);
    row("uncalibrated_physics", "physics, scenario's values",
        scoreTwin(sc.run, sample, kPhysics, label + ": physics at the scenario's values"),
        sample.size());
    row("calibrated_physics", "physics, fitted values",
        scoreTwin(calibrated, sample, kPhysics, label + ": physics at the fitted values"),
        sample.size());
    j["physics_sample"] = {{"segments", sample.size()},
                           {"of", segs.size()},
                           {"seed", seed},
                           {"max_segments", kPhysicsCheckSegments}};
  }
  return j;
}

// The report's charted segment: of those with a pose, the one at the 90th percentile of the
// mean yaw rates (a fast turn, not the fastest: that is often a pose glitch), or nullptr.
const LogSegment* fastTurn(const std::vector<LogSegment>& segs) {
  std::vector<std::pair<double, const LogSegment*>> rated;
  for (const LogSegment& s : segs)
    if (s.size() >= 2 && s.yaw_rad.size() == s.size())
      rated.push_back(
          {std::abs((s.yaw_rad.back() - s.yaw_rad.front()) / (s.t_s.back() - s.t_s[0])), &s});
  if (rated.empty()) return nullptr;
  std::sort(rated.begin(), rated.end());
  return rated[rated.size() * 9 / 10].second;
}

// How a parameter without a value says why: "at its lower bound 0.01: ...", or the fit's reason.
std::string noValueReason(const ParameterEstimate& p) {
  if (!p.at_bound.empty())
    return "at its " + p.at_bound + " bound " + showNumber(p.bound) + " " + p.unit +
           ": the log pushes it past its range, so no value";
  return "not identifiable: " + p.reason;
}

const char* verdict(const FitReport& r, bool any_identifiable, bool any_at_bound) {
  if (!r.converged) return "not_converged";
  if (any_at_bound) return "at_bound";
  if (r.misfit) return "misfit";
  return any_identifiable ? "calibrated" : "nothing_identifiable";
}

int runCalibrate(const std::string& command) {
  const CalibrateArgs& a = args;
  const InputLocation holdout_at{"command line", 0, "--holdout"};
  if (!(a.holdout >= 0 && a.holdout < 1))
    throw InputError(holdout_at, "a fraction in [0, 1)", showNumber(a.holdout));
  requireIntegerInRange(a.max_iterations, {"command line", 0, "--max-iterations"},
                        {1, 10000, "", "Ceres' iterations"});
  const Scenario sc = loadScenario(a.scenario, a.load);
  if (!(a.window_s >= 0))
    throw InputError({"command line", 0, "--window-s"}, "a window length in seconds, 0 or more",
                     showNumber(a.window_s));
  const LogReadOptions read = logReadOptions(a.log, sc.run);
  const DriveLog log = readDriveLog(a.logs, read);
  std::vector<std::string> warnings;
  if (const std::string w = wheelUnitWarning(log, read); !w.empty()) warnings.push_back(w);
  const std::vector<std::string> sensor_notes = sensorRateNotes(log, read);
  for (const std::string& n : sensor_notes) std::fprintf(stderr, "calibrate: %s\n", n.c_str());
  const std::vector<LogSegment> windows = cutWindows(log.segments, a.window_s);
  if (a.holdout > 0 && windows.size() < 2)
    throw InputError(holdout_at, "a log of at least 2 windows to hold some out",
                     std::to_string(windows.size()) + " window(s)");
  const Chosen chosen = chooseParameters(sc, log, a.fit);
  std::vector<std::string> inputs = inputFiles(sc);
  inputs.insert(inputs.end(), a.logs.begin(), a.logs.end());
  const OutputTarget target{a.out, inputs, command};
  checkFolderTarget(target);  // before the work: a refusal costs nothing

  const SegmentSplit split = splitSegments(windows, a.holdout, a.seed);
  size_t fit_samples = 0;
  for (const LogSegment& seg : split.fit) fit_samples += seg.size();
  if (fit_samples <= chosen.fit.size())
    throw InputError({a.logs.front(), 0, "t_s"},
                     "more samples in the fitted segments than the " +
                         std::to_string(chosen.fit.size()) +
                         " parameter(s) to fit: each sample is one equation a quantity, and n "
                         "unknowns need more than n of them (and a noise estimate one more)",
                     std::to_string(fit_samples) + " sample(s)");
  FitSettings fs;
  fs.params = chosen.fit;
  fs.max_iterations = a.max_iterations;
  fs.show_progress = ::isatty(2);
  std::fprintf(stderr, "calibrate: %zu parameter(s) on %zu segment(s), %zu held out\n",
               fs.params.size(), split.fit.size(), split.held_out.size());
  // The fit's replays at their own step; the check below at the scenario's.
  const Scenario coarse = fitScenario(sc);
  const FitReport r =
      fitSegments(coarse, split.fit, fs, [](const RunConfig& cfg, const LogSegment& s) {
        return replaySegment(cfg, s, kModel, ReplayInput::Wheels);
      });

  std::vector<const FitParameter*> fitted;
  std::vector<double> values;
  std::vector<ScenarioEdit> edits;
  bool any_at_bound = false;
  for (size_t i = 0; i < r.params.size(); ++i) {
    any_at_bound = any_at_bound || !r.params[i].at_bound.empty();
    if (r.params[i].identifiable && r.params[i].at_bound.empty()) {
      fitted.push_back(fs.params[i]);
      values.push_back(r.params[i].value);
      char buf[40];
      std::snprintf(buf, sizeof buf, "%.10g", r.params[i].value);
      edits.push_back({r.params[i].name, buf});
      if (r.params[i].name == "physics.longitudinal_friction_ratio")
        edits.push_back({"physics.contact_law", "ellipse"});
    }
  }
  const RunConfig calibrated = trialConfig(sc, fitted, values);
  const char* v = verdict(r, !fitted.empty(), any_at_bound);
  // A fit that converged with something determined is written, a misfit saying so in its head;
  // one that did not converge, determined nothing, or left a value on its bound (the others'
  // values are then those of a robot held there), is not.
  const bool written = r.converged && !fitted.empty() && !any_at_bound;
  char misfit_note[200];
  std::snprintf(misfit_note, sizeof misfit_note,
                "\nMISFIT: the residuals are %.3g times their stated noise (chi-square %.3g): the "
                "model's best values, not a fit to the noise",
                std::sqrt(r.reduced_chi_square), r.reduced_chi_square);

  nlohmann::json j;
  j["scenario"] = sc.source;
  j["logs"] = a.logs;
  j["columns_used"] = log.columns_used;
  j["twin"] = kModel.name() + ", the wheels following the log's measured speeds";
  j["segments"] = {{"fitted", split.fit.size()}, {"held_out", split.held_out.size()}};
  j["holdout_fraction"] = a.holdout;
  j["seed"] = a.seed;
  j["verdict"] = v;
  j["converged"] = r.converged;
  j["termination"] = r.termination;
  j["iterations"] = r.iterations;
  j["cost_before"] = r.cost_before;
  j["cost_after"] = r.cost_after;
  j["residuals"] = r.residuals;
  j["saturated_segments"] = r.saturated_segments;
  if (const std::string w = saturationWarning(r.saturated_segments, long(split.fit.size()));
      !w.empty())
    warnings.push_back(w);
  j["warnings"] = warnings;
  addSensorRates(j, log);
  j["reduced_chi_square"] = r.reduced_chi_square;
  j["misfit_chi_square"] = kMisfitChiSquare;
  j["residual_autocorrelation"] = r.autocorrelation;
  j["variance_inflation"] = r.variance_inflation;
  j["fit_seconds"] = r.seconds;
  CalibrationReport report;
  report.title = "amrtwin calibrate: " + sc.run.name;
  report.verdict = v;
  nlohmann::json params = nlohmann::json::array();
  for (const ParameterEstimate& p : r.params) {
    nlohmann::json e{{"name", p.name},
                     {"unit", p.unit},
                     {"scenario_value", p.initial},
                     {"identifiable", p.identifiable}};
    if (p.identifiable && p.at_bound.empty()) {
      e["value"] = p.value;
      e["std_error"] = p.std_error;
    } else {
      e["reason"] = noValueReason(p);
    }
    if (!p.at_bound.empty()) {
      e["at_bound"] = p.at_bound;
      e["bound"] = p.bound;
    }
    params.push_back(e);
    report.params.push_back({p.name, p.unit, p.initial, p.identifiable && p.at_bound.empty(),
                             p.value, p.std_error,
                             p.identifiable && p.at_bound.empty() ? "fitted" : noValueReason(p)});
  }
  for (const auto& nf : chosen.not_fitted) {
    params.push_back(nf);
    report.params.push_back(
        {nf["name"].get<std::string>(), "", 0, false, 0, 0, nf["reason"].get<std::string>()});
  }
  j["parameters"] = params;
  nlohmann::json corr = nlohmann::json::array();
  for (int i = 0; i < r.correlation.rows(); ++i) {
    std::vector<double> row(r.correlation.cols());
    for (int k = 0; k < r.correlation.cols(); ++k) row[k] = r.correlation(i, k);
    corr.push_back(row);
  }
  j["correlation"] = {{"names", r.correlated}, {"matrix", corr}};
  for (const QuantityResidual& q : r.quantities)
    j["residual_rms"].push_back({{"quantity", q.name},
                                 {"unit", q.unit},
                                 {"noise_scale", q.sigma},
                                 {"samples", q.samples},
                                 {"before", q.rms_before},
                                 {"after", q.rms_after}});
  for (const QuantityResidual& q : r.quantities)
    report.residuals.push_back({q.name, q.unit, q.sigma, q.rms_before, q.rms_after, q.samples});
  // The check: the fitted segments on the model and in physics (a seeded sample), or the
  // held-out ones.
  std::vector<CalibrationCheckRow> fitted_rows, held_rows;
  j["check"]["fitted_segments"] =
      checkJson(sc, calibrated, split.fit, split.held_out.empty(), a.seed, "fitted", fitted_rows);
  if (!split.held_out.empty())
    j["check"]["held_out_segments"] =
        checkJson(sc, calibrated, split.held_out, true, a.seed, "held out", held_rows);
  report.checks = fitted_rows;
  report.checks.insert(report.checks.end(), held_rows.begin(), held_rows.end());
  char summary[300];
  std::snprintf(summary, sizeof summary, "%s: %s, cost %.6g -> %.6g, reduced chi-square %.3g", v,
                r.termination.c_str(), r.cost_before, r.cost_after, r.reduced_chi_square);
  report.summary = summary;
  report.warnings = warnings;
  report.warnings.insert(report.warnings.end(), sensor_notes.begin(), sensor_notes.end());

  j["calibrated_yaml_written"] = written;
  OutputDir out(target);
  writeTextFile(out.path("calibration.json"), j.dump(2) + "\n");
  if (written)
    writeTextFile(out.path("calibrated.yaml"),
                  rewrittenScenario(sc.source, edits, a.out,
                                    "amrtwin calibrate: " + sc.source +
                                        " with the values fitted to the log (calibration.json: "
                                        "their standard errors)" +
                                        (r.misfit ? misfit_note : "")));
  if constexpr (kPicturesBuilt) {
    std::vector<Figure> charts;
    ReplayTrace before, after;
    const LogSegment* shown = fastTurn(split.fit);
    try {
      if (shown) {
        before = replaySegment(sc.run, *shown, kModel, ReplayInput::Wheels);
        after = replaySegment(calibrated, *shown, kModel, ReplayInput::Wheels);
      }
    } catch (const Interrupted&) {
      throw;
    } catch (const std::exception&) {  // no solution there: the residual chart alone
      before = after = ReplayTrace{};
    }
    charts = writeCalibrationCharts(report, shown ? *shown : LogSegment{}, before, after, out);
    writeTextFile(out.path("report.html"), calibrationReportHtml(report, charts));
  } else {
    std::fprintf(stderr, "amrtwin: note: %s: no charts, no report.html\n", kPicturesNotBuilt);
  }
  out.commit();

  for (const ParameterEstimate& p : r.params)
    if (p.identifiable && p.at_bound.empty())
      std::printf("%-44s %.6g +- %.2g %s\n", p.name.c_str(), p.value, p.std_error, p.unit.c_str());
    else
      std::printf("%-44s %s\n", p.name.c_str(), noValueReason(p).c_str());
  for (const auto& nf : chosen.not_fitted)
    std::printf("%-44s %s\n", nf["name"].get<std::string>().c_str(),
                nf["reason"].get<std::string>().c_str());
  std::printf("%s, %.1f s\n", summary, r.seconds);
  std::printf("%s", checkTableText(held_rows.empty() ? fitted_rows : held_rows).c_str());
  for (const std::string& w : warnings) std::fprintf(stderr, "warning: %s\n", w.c_str());
  if (r.saturated_segments > 0)
    std::fprintf(stderr,
                 "warning: %ld of %zu fitted segments saturate a motor at the scenario's values: "
                 "the twin cannot follow their wheel speeds\n",
                 r.saturated_segments, split.fit.size());
  if (r.misfit)
    std::fprintf(stderr,
                 "warning: the model misses the log: residuals %.3g times their noise "
                 "(calibrated.yaml says so)\n",
                 std::sqrt(r.reduced_chi_square));
  if (!written)
    std::fprintf(stderr, "warning: %s: no calibrated.yaml written\n",
                 !r.converged   ? "the fit did not converge"
                 : any_at_bound ? "a fitted value is at its bound"
                                : "the log determines none of the parameters");
  std::printf("wrote %s/\n", a.out.c_str());
  return a.strict && (!r.converged || r.misfit || any_at_bound || !warnings.empty()) ? 3 : 0;
}

}  // namespace

Command addCalibrateCommand(CLI::App& app) {
  CLI::App* c = app.add_subcommand(
      "calibrate", "fit a scenario's parameters to measured drive logs (Ceres Solver)");
  addLogInputs(c, "scenario file (the robot to calibrate)", args.scenario, args.logs, args.log,
               args.load);
  c->add_option("--fit", args.fit,
                "NAME,...: the parameters to fit (docs/calibration.md); default: what "
                "the log's columns determine");
  c->add_option("--holdout", args.holdout,
                "fraction of the segments held out of the fit to test it on, in [0, 1)");
  c->add_option("--window-s", args.window_s,
                "[s] each log segment cut into windows of this, each replayed from its own "
                "measured start (0: the segments as they are)");
  c->add_option("--seed", args.seed, "the held-out segments' shuffle");
  c->add_option("--max-iterations", args.max_iterations, "Ceres' iteration limit");
  c->add_option("--out", args.out, "output folder");
  c->add_flag("--strict", args.strict,
              "exit 3 when the fit does not converge, misses the log, leaves a value at its "
              "bound, or the log's wheel speeds are beyond the motor");
  return {c, runCalibrate};
}

}  // namespace amr::cli
