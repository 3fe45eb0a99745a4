// The comparisons the README states about the paper's experiments, checked on every backend.
#include <catch2/catch.hpp>

#include "io/run_writer.h"
#include "scenario/scenario.h"

using namespace amr;

namespace {
ScenarioRun runOf(const std::string& name) {
  static std::vector<Scenario> keep;  // ScenarioRun points at its scenario
  keep.reserve(8);
  keep.push_back(loadScenario(AMRTWIN_SOURCE_DIR "/worlds/" + name + ".yaml"));
  RunOptions opt;
  opt.physics_tracked = false;
  return runScenario(keep.back(), opt);
}
}  // namespace

TEST_CASE("smooth turning is cheaper than sharp, on the square and on the route, for every backend") {
  for (const auto& [sharp, smooth] : {std::pair{"square_sharp_corners", "square_rounded_corners"},
                                      std::pair{"route_sharp_turns", "route_smooth_turns"}}) {
    const ScenarioRun a = runOf(sharp), b = runOf(smooth);
    INFO(sharp << " vs " << smooth);
    REQUIRE(a.results.size() == b.results.size());
    for (size_t k = 0; k < a.results.size(); ++k) {
      INFO(a.results[k].backend);
      CHECK(b.results[k].charge_Ah < 0.9 * a.results[k].charge_Ah);   // README: 16-19 % less
      CHECK(b.results[k].energy_Wh < 0.9 * a.results[k].energy_Wh);
      CHECK(b.results[k].paper_integrated_torque_Nms < a.results[k].paper_integrated_torque_Nms);
    }
    // The paper's own Simulink-block figure agrees.
    CHECK(b.summary["paper_block"]["paper_current_figure_As"].get<double>() <
          a.summary["paper_block"]["paper_current_figure_As"].get<double>());
  }
}

TEST_CASE("on amrtwin's route the sharp strategy is faster, unlike the paper's (README)") {
  const ScenarioRun a = runOf("route_sharp_turns"), b = runOf("route_smooth_turns");
  CHECK(a.results[0].duration_s < b.results[0].duration_s);
  // The smooth route's duration lands near the paper's 65.6 s; the sharp one far below its 86.3 s.
  CHECK(b.results[0].duration_s == Approx(65.6).epsilon(0.02));
}
