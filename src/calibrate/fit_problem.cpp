#include "calibrate/fit_problem.h"

#include <ceres/ceres.h>
#include <glog/logging.h>

#include <Eigen/Eigenvalues>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <deque>
#include <memory>
#include <mutex>

#include "calibrate/log_residuals.h"
#include "common/interrupt.h"
#include "loop/state_check.h"

namespace amr {

namespace {

// The run configurations of the trials, each built once: Ceres evaluates every segment's block at
// the same points (the current one and its forward-difference neighbours, then the step's
// candidate), and trialConfig lumps the robot again (the extended model's Coulomb tables), which
// costs more than replaying a short segment. The last few points are kept (n + 1 are in use at
// a time, n parameters, one more per mirrored one); a point the robot cannot be is kept as refused.
// Shared by the threads.
class TrialConfigs {
 public:
  TrialConfigs(const Scenario& sc, const std::vector<const FitParameter*>& params)
      : sc_(sc), params_(params), capacity_(2 * params.size() + 4) {}

  // nullptr when trialConfig refuses the values.
  std::shared_ptr<const RunConfig> at(const std::vector<double>& values) {
    {
      const std::lock_guard<std::mutex> lock(mutex_);
      for (const auto& [v, cfg] : kept_)
        if (v == values) return cfg;
    }
    std::shared_ptr<const RunConfig> cfg;
    try {
      cfg = std::make_shared<const RunConfig>(trialConfig(sc_, params_, values));
    } catch (const std::exception&) {  // a trial the robot cannot be (its CoM off the footprint)
    }
    const std::lock_guard<std::mutex> lock(mutex_);
    kept_.emplace_back(values, cfg);
    if (kept_.size() > capacity_) kept_.pop_front();
    return cfg;
  }

 private:
  const Scenario& sc_;
  const std::vector<const FitParameter*>& params_;
  const size_t capacity_;
  std::mutex mutex_;
  std::deque<std::pair<std::vector<double>, std::shared_ptr<const RunConfig>>> kept_;
};

struct Setup {
  const std::vector<const FitParameter*>& params;
  const SegmentReplay& replay;
  TrialConfigs& trials;
};

// One segment's residuals at scaled values x[i][0] = θ_i/typical_i, and their derivatives by
// differences at kRelativeStep·|x| (kRelativeStep at 0), as Ceres' numeric differences step:
// forward, one replay of the segment per parameter; central for a mirrored parameter.
class SegmentCost : public ceres::DynamicCostFunction {
 public:
  SegmentCost(const Setup& s, const LogSegment& seg, std::vector<const LogQuantity*> q)
      : s_(s), seg_(seg), q_(std::move(q)) {
    for (size_t i = 0; i < s_.params.size(); ++i) AddParameterBlock(1);
    SetNumResiduals(count());
  }
  bool Evaluate(double const* const* x, double* residuals, double** jacobians) const override {
    if (pendingSignal() != 0) return false;  // the solve ends at the iteration's end (Progress)
    std::vector<double> at(s_.params.size());
    for (size_t i = 0; i < at.size(); ++i) at[i] = x[i][0];
    if (!residualsAt(at, residuals)) return false;
    if (!jacobians) return true;
    std::vector<double> up(static_cast<size_t>(count())), down(up.size());
    for (size_t i = 0; i < at.size(); ++i) {
      if (!jacobians[i]) continue;
      const double h = at[i] == 0 ? kRelativeStep : kRelativeStep * std::abs(at[i]);
      const bool central = s_.params[i]->mirrored;
      std::vector<double> shifted = at;
      shifted[i] = at[i] + h;
      if (!residualsAt(shifted, up.data())) return false;
      shifted[i] = at[i] - h;
      if (central && !residualsAt(shifted, down.data())) return false;
      const double* low = central ? down.data() : residuals;
      const double span = central ? 2 * h : h;
      for (int r = 0; r < count(); ++r) jacobians[i][r] = (up[size_t(r)] - low[r]) / span;
    }
    return true;
  }
  int count() const { return int(q_.size() * seg_.size()); }
  const std::vector<const LogQuantity*>& quantities() const { return q_; }

 private:
  bool residualsAt(const std::vector<double>& x, double* residuals) const {
    std::vector<double> v(x.size());
    for (size_t i = 0; i < v.size(); ++i) v[i] = x[i] * s_.params[i]->typical;
    const std::shared_ptr<const RunConfig> cfg = s_.trials.at(v);
    if (!cfg) return false;  // a trial the robot cannot be: step refused
    try {
      return writeResiduals(seg_, s_.replay(*cfg, seg_), q_, residuals);
    } catch (const std::exception&) {
      return false;  // the model has no answer there (its Coulomb solution failed): step refused
    }
  }

  const Setup& s_;
  const LogSegment& seg_;
  std::vector<const LogQuantity*> q_;
};

// One line an iteration on stderr when `show`; ends the solve at a signal (SIGINT, SIGTERM).
class Progress : public ceres::IterationCallback {
 public:
  bool show = false;
  ceres::CallbackReturnType operator()(const ceres::IterationSummary& it) override {
    if (show) std::fprintf(stderr, "\rcalibrate: iteration %d, cost %.6g  ", it.iteration, it.cost);
    return pendingSignal() != 0 ? ceres::SOLVER_ABORT : ceres::SOLVER_CONTINUE;
  }
};

// Stops the solve at the first accepted step that lowered χ² by under kNegligibleChiSquareDrop.
class NegligibleDrop : public ceres::IterationCallback {
 public:
  ceres::CallbackReturnType operator()(const ceres::IterationSummary& it) override {
    const bool negligible =
        it.iteration > 0 && it.step_is_successful && 2 * it.cost_change < kNegligibleChiSquareDrop;
    return negligible ? ceres::SOLVER_TERMINATE_SUCCESSFULLY : ceres::SOLVER_CONTINUE;
  }
};
const std::string kNegligibleDropMessage =
    "chi-square fell by under " + showNumber(kNegligibleChiSquareDrop) +
    " in an iteration: the parameters moved by under a third of their standard error";

struct Problem {
  ceres::Problem problem;
  std::vector<double> x;  // scaled values, one block each
  std::vector<ceres::ResidualBlockId> blocks;
  std::vector<const SegmentCost*> costs;
};

// Σ over residual blocks of the residuals, per quantity: Σr² and the count; and the lag-1 sums.
struct ResidualStats {
  std::vector<double> sum_sq;
  std::vector<long> count;
  double lag_product = 0, lag_square = 0;
};

ResidualStats residualStats(Problem& p, const std::vector<LogSegment>& segments) {
  ceres::Problem::EvaluateOptions eo;
  eo.residual_blocks = p.blocks;
  eo.apply_loss_function = false;
  std::vector<double> r;
  p.problem.Evaluate(eo, nullptr, &r, nullptr, nullptr);
  const auto& all = logQuantities();
  ResidualStats s{std::vector<double>(all.size(), 0.0), std::vector<long>(all.size(), 0)};
  size_t at = 0;
  for (size_t b = 0; b < p.costs.size(); ++b) {
    const size_t n = segments[b].size();
    for (const LogQuantity* q : p.costs[b]->quantities()) {
      const size_t k = size_t(q - all.data());
      for (size_t i = 0; i < n; ++i) {
        const double ri = r[at + i];
        s.sum_sq[k] += ri * ri;
        if (i + 1 < n) {
          s.lag_product += ri * r[at + i + 1];
          s.lag_square += ri * ri;
        }
      }
      s.count[k] += long(n);
      at += n;
    }
  }
  return s;
}

// JᵀJ over the free blocks, in the scaled parameters.
Eigen::MatrixXd normalMatrix(Problem& p, const std::vector<int>& free_params) {
  ceres::Problem::EvaluateOptions eo;
  eo.residual_blocks = p.blocks;
  for (int i : free_params) eo.parameter_blocks.push_back(&p.x[i]);
  ceres::CRSMatrix J;
  p.problem.Evaluate(eo, nullptr, nullptr, nullptr, &J);
  const int n = int(free_params.size());
  Eigen::MatrixXd H = Eigen::MatrixXd::Zero(n, n);
  Eigen::VectorXd row(n);
  for (int r = 0; r < J.num_rows; ++r) {
    row.setZero();
    for (int k = J.rows[r]; k < J.rows[r + 1]; ++k) row[J.cols[k]] = J.values[k];
    H.noalias() += row * row.transpose();
  }
  return H;
}

// The free parameters the normal matrix cannot resolve, with the reason; empty when all can.
std::vector<std::pair<int, std::string>> unresolved(const Eigen::MatrixXd& H) {
  std::vector<std::pair<int, std::string>> out;
  const int n = int(H.rows());
  std::vector<int> seen;
  for (int i = 0; i < n; ++i)
    if (std::sqrt(H(i, i)) < kMinSensitivity) {
      out.push_back({i, "the log's residuals do not change with it (sensitivity " +
                            showNumber(std::sqrt(H(i, i))) + " noise units per typical size)"});
      seen.push_back(i);
    }
  if (!out.empty()) return out;
  const Eigen::VectorXd d = H.diagonal().cwiseSqrt().cwiseInverse();
  const Eigen::MatrixXd C = d.asDiagonal() * H * d.asDiagonal();
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(C);
  const double top = eig.eigenvalues().maxCoeff();
  for (int k = 0; k < n; ++k) {
    if (eig.eigenvalues()[k] >= kRankTolerance * top) continue;
    int worst = 0;
    eig.eigenvectors().col(k).cwiseAbs().maxCoeff(&worst);
    out.push_back({worst, "rank-deficient: the log changes only a combination of it with others"});
  }
  return out;
}

// The reduced chi-square, the residuals' lag-1 autocorrelation within segments and the factor
// the covariance is inflated by: the misfit beyond the stated noise (when above 1), and the
// (1 + ρ)/(1 − ρ) of correlated samples (an AR(1) series has that many times fewer independent
// ones), at most the samples a segment has (a segment's series is at least one independent value).
// m free parameters, `samples` the mean samples per segment.
void noiseFigures(const ResidualStats& s, int m, double samples, FitReport& rep) {
  double sum_sq = 0;
  for (double v : s.sum_sq) sum_sq += v;
  rep.reduced_chi_square = sum_sq / double(std::max(1L, rep.residuals - long(m)));
  rep.autocorrelation = s.lag_square > 0 ? std::clamp(s.lag_product / s.lag_square, 0.0, 1.0) : 0.0;
  const double correlated =
      rep.autocorrelation < 1 ? (1 + rep.autocorrelation) / (1 - rep.autocorrelation) : samples;
  rep.variance_inflation =
      std::max(1.0, rep.reduced_chi_square) * std::clamp(correlated, 1.0, std::max(1.0, samples));
}

ceres::Solver::Summary solve(Problem& p, const FitSettings& settings) {
  ceres::Solver::Options o;
  o.linear_solver_type = ceres::DENSE_QR;
  o.num_threads = settings.threads;
  o.max_num_iterations = settings.max_iterations;
  o.logging_type = ceres::SILENT;
  Progress progress;
  progress.show = settings.show_progress;
  NegligibleDrop negligible;
  o.callbacks.push_back(&progress);
  o.callbacks.push_back(&negligible);
  ceres::Solver::Summary summary;
  ceres::Solve(o, &p.problem, &summary);
  if (settings.show_progress) std::fprintf(stderr, "\n");
  throwIfInterrupted();
  return summary;
}

}  // namespace

double fitStep(const RunConfig& cfg) {
  double dt = kFitStep_s;
  // With the contact's limit too: the model needs none, but every trial resolves the scenario
  // again with the load-time checks, which refuse a step the physics contact could not take.
  for (const StepLimit& l : timeStepLimits(cfg, true)) dt = std::min(dt, l.dt_max_s);
  return std::max(dt, cfg.dt_s);
}

Scenario fitScenario(const Scenario& sc) {
  Scenario coarse = sc;
  coarse.run.dt_s = coarse.given_run.dt_s = fitStep(sc.run);
  return coarse;
}

// Ceres logs through glog, which before InitGoogleLogging() writes "Logging before
// InitGoogleLogging()" and its warnings to stderr: what they say the FitReport says (Ceres'
// message, the covariance's failure), so glog is started once with only fatal messages kept,
// which it writes nowhere but stderr.
void quietCeresLogging() {
  static const bool once = [] {
    FLAGS_minloglevel = google::GLOG_FATAL;
    FLAGS_logtostderr = true;
    google::InitGoogleLogging("amrtwin");
    return true;
  }();
  (void)once;
}

FitReport fitSegments(const Scenario& sc, const std::vector<LogSegment>& segments,
                      const FitSettings& settings, const SegmentReplay& replay) {
  quietCeresLogging();
  const auto start = std::chrono::steady_clock::now();
  const std::vector<const FitParameter*>& params = settings.params;
  const int n = int(params.size());
  FitReport rep;
  TrialConfigs trials(sc, params);
  Setup setup{params, replay, trials};
  Problem p;
  p.x.resize(n);
  std::vector<double> initial(n);
  for (int i = 0; i < n; ++i) {
    initial[i] = scenarioValue(sc, *params[i]);
    p.x[i] = initial[i] / params[i]->typical;
  }
  // Which quantities each segment compares: those its log and the twin's trace both hold.
  const RunConfig initial_cfg = trialConfig(sc, params, initial);
  std::vector<double*> blocks;
  for (double& xi : p.x) blocks.push_back(&xi);
  for (const LogSegment& seg : segments) {
    throwIfInterrupted();
    if (settings.show_progress &&
        (p.costs.size() % 64 == 0 || p.costs.size() + 1 == segments.size()))
      std::fprintf(stderr, "\rcalibrate: first replays, %zu of %zu segments", p.costs.size() + 1,
                   segments.size());
    const ReplayTrace first = replay(initial_cfg, seg);
    rep.saturated_segments += first.saturated;
    auto* cost = new SegmentCost(setup, seg, comparedQuantities(seg, first));
    rep.residuals += cost->count();
    p.costs.push_back(cost);
    p.blocks.push_back(p.problem.AddResidualBlock(cost, nullptr, blocks));
  }
  if (settings.show_progress && !segments.empty()) std::fprintf(stderr, "\n");
  // The bounds, moved inside the range by the differencing step: a difference at a value on a
  // bound would ask for a trial outside it, which the registry refuses, and a Jacobian that
  // cannot be evaluated ends the solve (SegmentCost steps by kRelativeStep·|x|, kRelativeStep at
  // 0). Forward differences never step below the value: the lower bound is the range's own,
  // moved inside only for a mirrored parameter or a range that excludes it.
  const auto inside = [](double b) { return kRelativeStep * (std::abs(b) + 1); };
  for (int i = 0; i < n; ++i) {
    const Range& r = params[i]->range();
    const double lo = r.min / params[i]->typical, hi = r.max / params[i]->typical;
    const bool below = params[i]->mirrored || r.min_excluded;
    p.problem.SetParameterLowerBound(&p.x[i], 0, below ? lo + inside(lo) : lo);
    p.problem.SetParameterUpperBound(&p.x[i], 0, hi - inside(hi));
  }
  const ResidualStats before = residualStats(p, segments);
  double samples = 0;  // per segment, on average
  for (const LogSegment& seg : segments) samples += double(seg.size());
  samples /= double(std::max<size_t>(1, segments.size()));

  // Solve; hold at the scenario's value every parameter the log cannot determine; solve again.
  std::vector<std::string> why_not(n);
  std::vector<int> free_params;
  Eigen::MatrixXd cov;
  ceres::Solver::Summary summary;
  for (bool settled = false; !settled;) {
    for (int i = 0; i < n; ++i)
      if (!why_not[i].empty() && !p.problem.IsParameterBlockConstant(&p.x[i])) {
        p.x[i] = initial[i] / params[i]->typical;
        p.problem.SetParameterBlockConstant(&p.x[i]);
      }
    free_params.clear();
    for (int i = 0; i < n; ++i)
      if (why_not[i].empty()) free_params.push_back(i);
    cov.resize(0, 0);
    if (free_params.empty()) break;
    summary = solve(p, settings);
    rep.iterations += int(summary.iterations.size()) - 1;
    // A solve Ceres gave up on (a trial's replay refused near a bound: the CoM off the
    // footprint) leaves no Jacobian to judge the parameters by: not converged, Ceres' message.
    if (summary.termination_type == ceres::FAILURE) break;
    const Eigen::MatrixXd H = normalMatrix(p, free_params);
    settled = true;
    for (const auto& [k, reason] : unresolved(H)) {
      why_not[free_params[k]] = reason;
      settled = false;
    }
    if (settled) {  // the covariance, and the standard errors against the values
      ceres::Covariance::Options co;
      co.algorithm_type = ceres::DENSE_SVD;
      co.num_threads = settings.threads;
      ceres::Covariance covariance(co);
      std::vector<std::pair<const double*, const double*>> pairs;
      for (int a : free_params)
        for (int b : free_params) pairs.push_back({&p.x[a], &p.x[b]});
      const int m = int(free_params.size());
      cov = Eigen::MatrixXd::Zero(m, m);
      if (!covariance.Compute(pairs, &p.problem)) {
        for (int a : free_params) why_not[a] = "Ceres' covariance is singular";
        settled = false;
        continue;  // held at the scenario's values at the loop's top
      }
      for (int a = 0; a < m; ++a)
        for (int b = 0; b < m; ++b)
          covariance.GetCovarianceBlock(&p.x[free_params[a]], &p.x[free_params[b]], &cov(a, b));
      noiseFigures(residualStats(p, segments), m, samples, rep);
      // The worst-determined one is held, and the rest solved again: a pair that only
      // correlation leaves undetermined may determine the other once one is held.
      int worst = -1;
      double worst_ratio = kMaxRelativeStdError, worst_se = 0, worst_scale = 0;
      for (int a = 0; a < m; ++a) {
        const FitParameter& fp = *params[free_params[a]];
        const double se = std::sqrt(cov(a, a) * rep.variance_inflation) * fp.typical;
        const double scale = std::max(std::abs(p.x[free_params[a]] * fp.typical), fp.typical);
        if (se / scale > worst_ratio) {
          worst = free_params[a];
          worst_ratio = se / scale;
          worst_se = se;
          worst_scale = scale;
        }
      }
      if (worst >= 0) {
        why_not[worst] = "standard error " + showNumber(worst_se) + " " + params[worst]->unit() +
                         " exceeds " + showNumber(kMaxRelativeStdError) + " of " +
                         showNumber(worst_scale);
        settled = false;
      }
    }
  }

  const ResidualStats after = residualStats(p, segments);
  noiseFigures(after, int(free_params.size()), samples, rep);
  rep.cost_before = rep.cost_after = 0;
  for (size_t k = 0; k < logQuantities().size(); ++k) {
    rep.cost_before += 0.5 * before.sum_sq[k];
    rep.cost_after += 0.5 * after.sum_sq[k];
    if (before.count[k] == 0) continue;
    const LogQuantity& q = logQuantities()[k];
    const double c = double(before.count[k]);
    rep.quantities.push_back({q.name, q.unit, q.sigma, before.count[k],
                              q.sigma * std::sqrt(before.sum_sq[k] / c),
                              q.sigma * std::sqrt(after.sum_sq[k] / c)});
  }
  const bool stopped = summary.termination_type == ceres::USER_SUCCESS;
  rep.converged = free_params.empty() || summary.termination_type == ceres::CONVERGENCE || stopped;
  rep.termination = free_params.empty() ? "nothing the log can determine: no solve"
                    : stopped           ? kNegligibleDropMessage
                                        : summary.message;
  rep.misfit = rep.converged && rep.reduced_chi_square > kMisfitChiSquare;
  for (int i = 0; i < n; ++i) {
    ParameterEstimate e;
    e.name = params[i]->name();
    e.unit = params[i]->unit();
    e.initial = initial[i];
    e.identifiable = why_not[i].empty();
    e.reason = why_not[i];
    rep.values.push_back(p.x[i] * params[i]->typical);
    if (e.identifiable) e.value = rep.values.back();
    const double lo = p.problem.GetParameterLowerBound(&p.x[i], 0),
                 hi = p.problem.GetParameterUpperBound(&p.x[i], 0);
    if (e.identifiable && p.x[i] - lo <= inside(lo)) e.at_bound = "lower";
    if (e.identifiable && hi - p.x[i] <= inside(hi)) e.at_bound = "upper";
    // The range's own bound, or the one moved inside when the range excludes it.
    const Range& range = params[i]->range();
    const bool moved = params[i]->mirrored || range.min_excluded;
    if (e.at_bound == "lower") e.bound = moved ? lo * params[i]->typical : range.min;
    if (e.at_bound == "upper") e.bound = range.max;
    rep.params.push_back(e);
  }
  const int m = int(cov.rows());
  rep.correlation = Eigen::MatrixXd::Identity(m, m);
  for (int a = 0; a < m; ++a) {
    const int i = free_params[a];
    rep.correlated.push_back(params[i]->name());
    for (int b = 0; b < m; ++b)
      if (a != b) rep.correlation(a, b) = cov(a, b) / std::sqrt(cov(a, a) * cov(b, b));
    rep.params[i].std_error = std::sqrt(cov(a, a) * rep.variance_inflation) * params[i]->typical;
  }
  rep.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return rep;
}

}  // namespace amr
