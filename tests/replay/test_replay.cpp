#include <catch2/catch.hpp>
#include <chrono>
#include <cmath>

#include "common/input_error.h"
#include "loop/analytic_backend.h"
#include "replay/replay.h"
#include "scenario/scenario.h"

using namespace amr;

namespace {
const std::string kRounded = AMRTWIN_SOURCE_DIR "/worlds/square_rounded_corners.yaml";

// A log of what the analytic model did on its own run, sampled as the run logs (every 10 ms).
LogSegment logOf(const BackendResult& r) {
  LogSegment s;
  s.source = "synthetic";
  for (const LogRow& row : r.log) {
    s.t_s.push_back(row.t_s);
    s.wheel_left_rad_s.push_back(row.wheel_speed_rad_s[kFrontLeft]);
    s.wheel_right_rad_s.push_back(row.wheel_speed_rad_s[kFrontRight]);
    s.x_m.push_back(row.pose.x_m);
    s.y_m.push_back(row.pose.y_m);
    s.yaw_rad.push_back(row.pose.theta_rad);
    s.yaw_rate_rad_s.push_back(row.w_rad_s);
    s.current_left_A.push_back(row.current_A[kFrontLeft] + row.current_A[kRearLeft]);
  }
  return s;
}

double rms(const std::vector<double>& a, const std::vector<double>& b) {
  double s = 0;
  for (size_t i = 0; i < a.size(); ++i) s += (a[i] - b[i]) * (a[i] - b[i]);
  return std::sqrt(s / static_cast<double>(a.size()));
}

// The replayed wheels follow the logged ones through the same PI loop and the model-matched
// feed-forward, so they lag the log by the loop's tracking error once more: a fraction of a
// percent of the wheel speed (the run's own lag behind its profile, test_analytic_backend's
// kModelMatchedPose_m). Over the 4 m square that is millimetres of end position.
constexpr double kReplayEndPosition_m = 5e-3;
constexpr double kReplayEndHeading_rad = 5e-3;
// [rad/s] the yaw rate's RMS difference: the targets are linear between 10 ms samples of a
// profile that ramps the yaw rate at 6 rad/s², and the loop's lag, below 1 % of its 1.5 rad/s.
constexpr double kReplayYawRateRms_rad_s = 0.015;
// [A] the currents: the same torques but where the feed-forward switches: its accelerations come
// from the 10 ms samples' slopes instead of the profile's steps, and its Coulomb terms switch
// with sgn(ω) a sample earlier or later, up to 1.8 A for one sample at a corner's yaw ramps
// (measured: 14 of 1334 samples beyond 0.05 A). Elsewhere the currents agree within 0.05 A.
constexpr double kReplayCurrent_A = 0.05;
constexpr double kFeedforwardSwitchSamples = 0.02;  // of the samples: a few at each corner
}  // namespace

TEST_CASE("replay of the analytic model's own log reproduces it", "[replay]") {
  const Scenario sc = loadScenario(kRounded);
  RunConfig cfg = sc.run;
  cfg.variant = Variant::Extended;
  const BackendResult run = runAnalytic(cfg);
  const LogSegment seg = logOf(run);
  REQUIRE(seg.size() > 100);
  const BackendId id{BackendId::Engine::Analytic, Variant::Extended, false};
  const auto t0 = std::chrono::steady_clock::now();
  const ReplayTrace tr = replaySegment(cfg, seg, id, ReplayInput::Wheels);
  const double wall_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const double sim_s = seg.t_s.back() - seg.t_s.front() + ReplayOptions{}.spin_up_s;
  WARN("analytic replay: " << sim_s / cfg.dt_s / wall_s << " steps/s");
  REQUIRE(tr.t_s.size() == seg.size());
  const size_t n = seg.size() - 1;
  CHECK(std::hypot(tr.x_m[n] - seg.x_m[n], tr.y_m[n] - seg.y_m[n]) < kReplayEndPosition_m);
  CHECK(std::abs(tr.yaw_rad[n] - seg.yaw_rad[n]) < kReplayEndHeading_rad);
  CHECK(rms(tr.yaw_rate_rad_s, seg.yaw_rate_rad_s) < kReplayYawRateRms_rad_s);
  long off = 0;
  for (size_t i = 0; i < seg.size(); ++i)
    off += std::abs(tr.current_left_A[i] - seg.current_left_A[i]) > kReplayCurrent_A;
  CHECK(static_cast<double>(off) < kFeedforwardSwitchSamples * static_cast<double>(seg.size()));
  CHECK_FALSE(tr.saturated);
}

TEST_CASE("replay refuses a log without what it drives with", "[replay]") {
  const Scenario sc = loadScenario(kRounded);
  LogSegment seg;
  seg.source = "log.csv";
  seg.first_line = 2;
  seg.t_s = {0, 0.01, 0.02};
  seg.wheel_left_rad_s = seg.wheel_right_rad_s = {1, 1, 1};
  const BackendId id{BackendId::Engine::Analytic, Variant::Extended, false};
  try {
    replaySegment(sc.run, seg, id, ReplayInput::Commands);
    FAIL("no error");
  } catch (const InputError& e) {
    CHECK(e.where().file == "log.csv");
    CHECK(e.where().line == 2);
    CHECK(e.where().field == "cmd_left_rad_s");
  }
}
