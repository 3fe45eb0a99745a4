// The calibration's least-squares problem: the scenario's run configuration with trial values of
// the chosen parameters (fit_parameters.h), each log segment replayed on it, the residuals
// (log_residuals.h) minimised by Ceres Solver. One residual block per segment (Ceres evaluates
// them on its threads), derivatives by forward differences in the scaled parameters (central for a
// mirrored one), bounds from the parameters' ranges. After the solve: which parameters the log
// determines, their standard errors (ceres::Covariance) and correlations.
#pragma once

#include <Eigen/Core>
#include <functional>
#include <string>
#include <vector>

#include "calibrate/fit_parameters.h"
#include "io/drive_log.h"
#include "replay/replay.h"

namespace amr {

// The twin a fit replays its segments on: replaySegment on the extended analytic model in the
// command; a closed-form model in the tests. Called from several threads at once.
using SegmentReplay = std::function<ReplayTrace(const RunConfig&, const LogSegment&)>;

// Forward differences with this step in the scaled parameter (θ/typical): 1e-3 of a typical
// value. Far above the replay's rounding (1e-12 relative), far below any parameter's effect scale;
// the replay's stick-slip switches are smoothed by the wheel-speed loop, so a step this size
// crosses none of them in a steady window (tests/calibrate/test_fit.cpp: central differences at
// this step and a tenth of it agree to 0.1 %, forward differences at this step with them to 1 %).
// Forward, not central: n + 1 replays of the log per Jacobian instead of 2n + 1 (central only
// for a mirrored parameter, fit_parameters.h, where the forward error is the whole slope).
constexpr double kRelativeStep = 1e-3;
// A parameter whose whole-log sensitivity |∂r/∂(θ/typical)| is below this (in noise units) moves
// no residual by a thousandth of its noise when it changes by its typical size: the log does not
// see it.
constexpr double kMinSensitivity = 1e-3;
// Directions of the normal matrix (scaled to unit diagonal) whose eigenvalue is below this
// fraction of the largest are rank-deficient: 1e-10 is a condition number of 1e5 in the Jacobian,
// where differences at kRelativeStep leave no significant digit.
constexpr double kRankTolerance = 1e-10;
// A standard error above this fraction of the value (of the typical size, for a value near 0)
// leaves the value undetermined: the data cannot tell it from half or twice itself.
constexpr double kMaxRelativeStdError = 0.5;
// A reduced chi-square above this (residual RMS three times the stated noise) says the model
// cannot represent the log: reported as a misfit, not a calibration.
constexpr double kMisfitChiSquare = 9.0;

// [s] The step the fit's replays take on the model: twice the scenarios' 1 ms. Measured on
// tools/bench_calibrate.sh's log (6 minutes, `amrtwin replay` at 1 and 2 ms): the poses differ by
// 0.08 mm RMS (1 mm at most) and the headings by 2.6e-4 rad RMS, under 1.3 % of the residuals'
// noise scales (log_residuals.cpp), and the fitted values by under a tenth of their standard
// errors (README, Speed); the replay's cost is its steps.
constexpr double kFitStep_s = 0.002;
// The step a fit replays cfg at: kFitStep_s, or finer when the robot's dynamics need it
// (loop/state_check.h's limits, the contact's included: a trial passes the load-time checks), never
// finer than cfg's own.
double fitStep(const RunConfig& cfg);
// The scenario a fit's trials start from: sc at fitStep, in its resolved run and in its spec
// (a trial resolves the spec again, fit_parameters.h's trialConfig, so a step set only in the run
// would be lost and every trial replayed at the file's step).
Scenario fitScenario(const Scenario& sc);

// The solve stops when an iteration lowers χ² (2·cost, residuals in noise units) by less than
// this: a step of Δχ² = δ moves the parameters by about √δ of their standard error (before the
// inflation for misfit and correlated samples, which only widens it), so 0.1 is under a third of
// one: no statistically meaningful improvement is left. On an hour of log Ceres' own relative
// tolerances (10⁻⁶ of a cost of 3·10⁵) spend most iterations on such steps.
constexpr double kNegligibleChiSquareDrop = 0.1;

struct FitSettings {
  std::vector<const FitParameter*> params;
  int threads = 2;
  int max_iterations = 50;
  bool show_progress = false;  // one line per iteration on stderr
};

struct ParameterEstimate {
  std::string name, unit;
  double initial = 0;  // the scenario's value
  bool identifiable = false;
  double value = 0;      // only when identifiable
  double std_error = 0;  // only when identifiable
  std::string reason;    // why not identifiable
  // "lower" or "upper" when the fitted value ended on that bound of its range (within the
  // differencing step that keeps trials inside it): the log pushes it past the range, so the
  // value is the bound's, not a result. Empty otherwise.
  std::string at_bound;
  double bound = 0;  // [unit] that bound
};

struct QuantityResidual {
  std::string name, unit;
  double sigma = 0;
  long samples = 0;
  double rms_before = 0, rms_after = 0;  // [unit]
};

struct FitReport {
  bool converged = false;
  bool misfit = false;      // converged, but its residuals are kMisfitChiSquare over the noise
  std::string termination;  // Ceres' message
  int iterations = 0;
  double cost_before = 0, cost_after = 0;  // ½Σr², r in noise units
  long residuals = 0;
  // Segments whose replay at the scenario's values hit a motor's voltage or current limit: their
  // wheels could not follow the log's, so the fit holds them against a robot that lags.
  long saturated_segments = 0;
  double reduced_chi_square = 0;  // 2·cost/(m − n)
  double autocorrelation = 0;     // lag-1 correlation of the residuals within segments
  double variance_inflation = 1;  // max(1, χ²_red)·(1 + ρ)/(1 − ρ): applied to the covariance
  std::vector<ParameterEstimate> params;
  std::vector<std::string> correlated;  // names of the identifiable ones, the matrix's order
  Eigen::MatrixXd correlation;
  std::vector<QuantityResidual> quantities;
  double seconds = 0;
  // The trial values of every parameter the fit was asked for: identifiable ones fitted, the rest
  // the scenario's.
  std::vector<double> values;
};

FitReport fitSegments(const Scenario& sc, const std::vector<LogSegment>& segments,
                      const FitSettings& settings, const SegmentReplay& replay);

}  // namespace amr
