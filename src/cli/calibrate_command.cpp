#include "cli/calibrate_command.h"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>

#include "calibrate/fit_problem.h"
#include "calibrate/holdout.h"
#include "calibrate/log_windows.h"
#include "cli/log_flags.h"
#include "common/input_error.h"
#include "common/input_limits.h"
#include "io/csv_format.h"
#include "io/scenario_rewrite.h"
#include "output/output_dir.h"
#include "replay/replay_score.h"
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

std::vector<ReplayTrace> replayAll(const RunConfig& cfg, const std::vector<LogSegment>& segs,
                                   const BackendId& id) {
  std::vector<ReplayTrace> out;
  for (const LogSegment& s : segs) out.push_back(replaySegment(cfg, s, id, ReplayInput::Wheels));
  return out;
}

// The held-out figures of the README's table (replay/replay_score.h): the RMS over segments of the
// error of each segment's mean yaw rate and of its end position, and the yaw rate's over samples.
nlohmann::json errorsJson(const std::vector<LogSegment>& segs,
                          const std::vector<ReplayTrace>& traces) {
  ReplayScore score;
  for (size_t i = 0; i < segs.size(); ++i) score.add(segs[i], traces[i]);
  nlohmann::json j{{"segments", segs.size()}};
  for (const auto& [name, sum] : score.quantities())
    if (sum.n > 0) j[name + "_rms"] = sum.rms();
  return j;
}

// The twins on `segs`: ideal differential drive, the model and physics, before and after.
nlohmann::json checkJson(const Scenario& sc, const RunConfig& calibrated,
                         const std::vector<LogSegment>& segs, bool physics) {
  nlohmann::json j;
  std::vector<ReplayTrace> ideal;
  for (const LogSegment& s : segs)
    ideal.push_back(idealDiffDrive(s, sc.run.robot.wheel_radius_m, sc.run.robot.track_m));
  j["ideal_diff_drive"] = errorsJson(segs, ideal);
  j["uncalibrated_model"] = errorsJson(segs, replayAll(sc.run, segs, kModel));
  j["calibrated_model"] = errorsJson(segs, replayAll(calibrated, segs, kModel));
  if (physics) {
    std::fprintf(stderr, "calibrate: physics replays of %zu segments\n", segs.size());
    j["uncalibrated_physics"] = errorsJson(segs, replayAll(sc.run, segs, kPhysics));
    j["calibrated_physics"] = errorsJson(segs, replayAll(calibrated, segs, kPhysics));
  }
  return j;
}

const char* verdict(const FitReport& r, bool any_identifiable) {
  if (!r.converged) return "not_converged";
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
  const DriveLog log = readDriveLog(a.logs, logReadOptions(a.log, sc.run));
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
  for (size_t i = 0; i < r.params.size(); ++i)
    if (r.params[i].identifiable) {
      fitted.push_back(fs.params[i]);
      values.push_back(r.params[i].value);
      char buf[40];
      std::snprintf(buf, sizeof buf, "%.10g", r.params[i].value);
      edits.push_back({r.params[i].name, buf});
      if (r.params[i].name == "physics.longitudinal_friction_ratio")
        edits.push_back({"physics.contact_law", "ellipse"});
    }
  const RunConfig calibrated = trialConfig(sc, fitted, values);
  const char* v = verdict(r, !fitted.empty());
  // A fit that converged with something determined is written, a misfit saying so in its head;
  // one that did not converge, or determined nothing, is not.
  const bool written = r.converged && !fitted.empty();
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
  j["reduced_chi_square"] = r.reduced_chi_square;
  j["misfit_chi_square"] = kMisfitChiSquare;
  j["residual_autocorrelation"] = r.autocorrelation;
  j["variance_inflation"] = r.variance_inflation;
  j["fit_seconds"] = r.seconds;
  nlohmann::json params = nlohmann::json::array();
  for (const ParameterEstimate& p : r.params) {
    nlohmann::json e{{"name", p.name},
                     {"unit", p.unit},
                     {"scenario_value", p.initial},
                     {"identifiable", p.identifiable}};
    if (p.identifiable) {
      e["value"] = p.value;
      e["std_error"] = p.std_error;
    } else {
      e["reason"] = "not identifiable: " + p.reason;
    }
    params.push_back(e);
  }
  for (const auto& nf : chosen.not_fitted) params.push_back(nf);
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
  // The check: the fitted segments on the model and in physics, or the held-out ones.
  j["check"]["fitted_segments"] = checkJson(sc, calibrated, split.fit, split.held_out.empty());
  if (!split.held_out.empty())
    j["check"]["held_out_segments"] = checkJson(sc, calibrated, split.held_out, true);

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
  out.commit();

  for (const ParameterEstimate& p : r.params)
    if (p.identifiable)
      std::printf("%-44s %.6g +- %.2g %s\n", p.name.c_str(), p.value, p.std_error, p.unit.c_str());
    else
      std::printf("%-44s not identifiable: %s\n", p.name.c_str(), p.reason.c_str());
  for (const auto& nf : chosen.not_fitted)
    std::printf("%-44s %s\n", nf["name"].get<std::string>().c_str(),
                nf["reason"].get<std::string>().c_str());
  std::printf("%s: %s, cost %.6g -> %.6g, reduced chi-square %.3g, %.1f s\n", v,
              r.termination.c_str(), r.cost_before, r.cost_after, r.reduced_chi_square, r.seconds);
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
    std::fprintf(
        stderr, "warning: %s: no calibrated.yaml written\n",
        !r.converged ? "the fit did not converge" : "the log determines none of the parameters");
  std::printf("wrote %s/\n", a.out.c_str());
  return a.strict && (!r.converged || r.misfit) ? 3 : 0;
}

}  // namespace

Command addCalibrateCommand(CLI::App& app) {
  CLI::App* c = app.add_subcommand(
      "calibrate", "fit a scenario's parameters to measured drive logs (Ceres Solver)");
  addLogInputs(c, "scenario file (the robot to calibrate)", args.scenario, args.logs, args.log,
               args.load);
  c->add_option("--fit", args.fit,
                "NAME,...: the parameters to fit (README: Calibrating the twin); default: what "
                "the log's columns determine");
  c->add_option("--holdout", args.holdout,
                "fraction of the segments held out of the fit to test it on, in [0, 1)");
  c->add_option("--window-s", args.window_s,
                "[s] each log segment cut into windows of this, each replayed from its own "
                "measured start (0: the segments as they are)");
  c->add_option("--seed", args.seed, "the held-out segments' shuffle");
  c->add_option("--max-iterations", args.max_iterations, "Ceres' iteration limit");
  c->add_option("--out", args.out, "output folder");
  c->add_flag("--strict", args.strict, "exit 3 when the fit does not converge or misses the log");
  return {c, runCalibrate};
}

}  // namespace amr::cli
