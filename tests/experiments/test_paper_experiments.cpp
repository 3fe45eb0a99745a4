// The comparisons the README states about the paper's experiments, checked on every backend.
#include <catch2/catch.hpp>

#include "run/run_scenario.h"
#include "scenario/scenario.h"

using namespace amr;

namespace {
// The smooth strategies draw 12-17 % less charge and energy than the sharp ones on every backend
// (README); the check asks for at least 10 %, so a change that erodes the paper's conclusion fails.
constexpr double kSmoothAtMostOfSharp = 0.9;
// The smooth route lasts 66.1 s against the paper's 65.6 s: the route is amrtwin's, so only 2 %.
constexpr double kSmoothRouteTimeToPaper = 0.02;
constexpr double kPaperSmoothRouteDuration_s = 65.6;  // the paper's smooth-turning experiment
// Pose tracking ends the tight-corner runs within its deadband (5 mm) plus the slip of the last
// corner it is still correcting (measured 9.8 mm on the rounded square, 10.0 mm on the smooth
// route, against 92 and 49 mm open loop).
constexpr double kTrackedFinalPoseError_m = 0.02;
// ... and at least halves the open-loop error, or tracking is not doing its job.
constexpr double kTrackedAtMostOfOpenLoop = 0.5;

ScenarioRun runOf(const std::string& name, bool tracked = false) {
  static std::vector<Scenario> keep;  // ScenarioRun points at its scenario
  keep.reserve(16);
  keep.push_back(loadScenario(AMRTWIN_SOURCE_DIR "/worlds/" + name + ".yaml"));
  RunOptions opt;
  opt.physics_tracked = tracked;
  return runScenario(keep.back(), opt);
}
}  // namespace

TEST_CASE(
    "smooth turning is cheaper than sharp, on the square and on the route, for every backend") {
  for (const auto& [sharp, smooth] : {std::pair{"square_sharp_corners", "square_rounded_corners"},
                                      std::pair{"route_sharp_turns", "route_smooth_turns"}}) {
    const ScenarioRun a = runOf(sharp), b = runOf(smooth);
    INFO(sharp << " vs " << smooth);
    REQUIRE(a.results.size() == b.results.size());
    for (size_t k = 0; k < a.results.size(); ++k) {
      INFO(a.results[k].backend);
      CHECK(b.results[k].charge_Ah < kSmoothAtMostOfSharp * a.results[k].charge_Ah);
      CHECK(b.results[k].energy_Wh < kSmoothAtMostOfSharp * a.results[k].energy_Wh);
      CHECK(b.results[k].paper_integrated_torque_Nms < a.results[k].paper_integrated_torque_Nms);
    }
    // The paper's own Simulink-block figure agrees.
    CHECK(b.paper_block.paper_current_figure_As < a.paper_block.paper_current_figure_As);
  }
}

TEST_CASE("on amrtwin's route the sharp strategy is faster, unlike the paper's (README)") {
  const ScenarioRun a = runOf("route_sharp_turns"), b = runOf("route_smooth_turns");
  CHECK(a.results[0].duration_s < b.results[0].duration_s);
  // The smooth route's duration lands near the paper's 65.6 s; the sharp one far below its 86.3 s.
  CHECK(b.results[0].duration_s ==
        Approx(kPaperSmoothRouteDuration_s).epsilon(kSmoothRouteTimeToPaper));
}

TEST_CASE("pose tracking brings the slipping robot back onto the tight smooth corners' path") {
  for (const char* name : {"square_rounded_corners", "route_smooth_turns"}) {
    const ScenarioRun r = runOf(name, true);
    INFO(name);
    const BackendResult& open = r.results[r.results.size() - 2];
    const BackendResult& tracked = r.results.back();
    REQUIRE(tracked.backend == "physics:tracked");
    CHECK(tracked.final_pose_error_m < kTrackedFinalPoseError_m);
    CHECK(tracked.final_pose_error_m < kTrackedAtMostOfOpenLoop * open.final_pose_error_m);
  }
}
