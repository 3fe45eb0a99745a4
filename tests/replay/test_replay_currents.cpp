// What a replay predicts for the motors (issue 30 item 2), against a truth made by another path:
// the commanded physics run of the smooth route on a floor of grip 0.8 (calibrate/commanded_log.h:
// the robot's own controllers following the route), its wheels sensed by 2048-count encoders
// differenced at 100 Hz. The extended model, replaying the log's measured wheel speeds in the
// fit's windows at the true grip, must give the sides' currents the run had.
#include <catch2/catch.hpp>
#include <cmath>

#include "../calibrate/commanded_log.h"
#include "calibrate/fit_problem.h"
#include "calibrate/log_windows.h"
#include "replay/replay.h"

using namespace amr;
using namespace amr::test;

namespace {
// [A] The replayed side currents' RMS error allowed against the run's: the larger of 0.1 A and
// 15 % of the currents' own RMS (issue 30). The commanded run's own model-against-physics
// difference in the currents (the model's mean |I| 0.315 A a wheel against physics' 0.319) and
// the 20 mA sensor noise are far inside it; a replay that chases the encoders' quantised steps
// is 0.95 A off (issue 30), far outside.
constexpr double kCurrentError_A = 0.1;
constexpr double kCurrentErrorFraction = 0.15;
}  // namespace

TEST_CASE("replay: the side currents along a commanded physics run's measured wheels are the run's",
          "[replay][physics][truth]") {
  const BackendId model{BackendId::Engine::Analytic, Variant::Extended, false};
  const RunConfig truth =
      trialConfig(fitScenario(smoothRoute()), named({"floor.lateral_friction"}), {0.8});
  double err2 = 0, meas2 = 0, twin2 = 0, cross = 0;
  long n = 0;
  for (const LogSegment& w : cutWindows({gripLog()}, kDefaultWindow_s)) {
    const ReplayTrace t = replaySegment(truth, w, model, ReplayInput::Wheels);
    for (size_t i = 0; i < w.size(); ++i)
      for (const auto& [a, b] : {std::pair{t.current_left_A[i], w.current_left_A[i]},
                                 std::pair{t.current_right_A[i], w.current_right_A[i]}}) {
        err2 += (a - b) * (a - b);
        meas2 += b * b;
        twin2 += a * a;
        cross += a * b;
        ++n;
      }
  }
  const double error = std::sqrt(err2 / double(n)), measured = std::sqrt(meas2 / double(n));
  INFO("side currents: error RMS " << error << " A, the run's RMS " << measured
                                   << " A, the replay's " << std::sqrt(twin2 / double(n))
                                   << " A, correlation " << cross / std::sqrt(meas2 * twin2)
                                   << " (uncentred), " << n << " samples");
  CHECK(error < std::max(kCurrentError_A, kCurrentErrorFraction * measured));
}
