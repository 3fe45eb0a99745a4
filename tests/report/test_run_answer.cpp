// The answer at the top of the terminal and of report.html (report/run_answer.h), on hand-made
// runs whose figures give the sentences by arithmetic.
#include <catch2/catch.hpp>

#include "report/run_answer.h"

using namespace amr;
using Catch::Matchers::Contains;

namespace {

BackendResult result(const char* backend, double charge_Ah, double duration_s) {
  BackendResult r;
  r.backend = backend;
  r.id.engine =
      std::string(backend) == "physics" ? BackendId::Engine::Physics : BackendId::Engine::Analytic;
  r.id.variant = Variant::Extended;
  r.charge_Ah = charge_Ah;
  r.duration_s = duration_s;
  return r;
}

Scenario scenario(const char* name, double side_m) {
  Scenario sc;
  sc.run.name = name;
  sc.route.waypoints_m = {{0, 0}, {side_m, 0}, {side_m, side_m}};
  return sc;
}

ScenarioRun runOf(const Scenario& sc, std::vector<BackendResult> results) {
  ScenarioRun run;
  run.scenario = &sc;
  run.results = std::move(results);
  return run;
}

// physics against the extended model, charge_relative as physics/model − 1.
BackendDifference gap(double charge_relative) {
  BackendDifference d;
  d.of.engine = BackendId::Engine::Physics;
  d.against.variant = Variant::Extended;
  d.charge_relative = charge_relative;
  return d;
}

}  // namespace

TEST_CASE("answer: the cheapest way of driving one route, from contact physics") {
  const Scenario sharp = scenario("sharp", 1), rounded = scenario("rounded", 1);
  ScenarioRun a =
      runOf(sharp, {result("analytic:extended", 0.001, 20), result("physics", 0.003, 20)});
  ScenarioRun b =
      runOf(rounded, {result("analytic:extended", 0.004, 15), result("physics", 0.002, 15)});
  a.differences = {gap(0.01)};
  b.differences = {gap(-0.02)};
  const RunAnswer ans = runAnswer({&a, &b});
  REQUIRE(ans.lines.size() == 3);
  // physics: 2 mAh (rounded) against 3 mAh (sharp): +50 %; the extended model's cheaper 1 mAh
  // for sharp is not the answer.
  CHECK_THAT(ans.lines[0], Contains("rounded costs least of the 2 ways") &&
                               Contains("(contact physics): 2 mAh") &&
                               Contains("sharp +50.0 % charge, 20.00 s"));
  CHECK(ans.lines[1] ==
        "Contact physics and the extended model agree within 2.0 % in charge on every scenario "
        "(the largest gap: rounded).");
  CHECK(ans.lines[2] == "Every backend drove as asked: no warning.");
}

TEST_CASE("answer: a way that did not drive as asked is never the cheapest") {
  const Scenario sharp = scenario("sharp", 1), rounded = scenario("rounded", 1);
  ScenarioRun a = runOf(sharp, {result("physics", 0.003, 20)});
  ScenarioRun b = runOf(rounded, {result("physics", 0.002, 15)});
  b.results[0].warnings.push_back({"goal_missed", "ended 0.2 m from the goal"});
  const RunAnswer ans = runAnswer({&a, &b});
  REQUIRE(ans.lines.size() == 2);
  // sharp is the answer at 3 mAh; rounded draws 2/3 − 1 = −33.3 % less but missed its goal.
  CHECK_THAT(ans.lines[0], Contains("sharp costs least") &&
                               Contains("rounded -33.3 % charge, 15.00 s (with warnings)"));
  CHECK(ans.lines[1] == "1 warning (each in full below): rounded physics goal_missed.");
}

TEST_CASE("answer: different routes are answered apart, and models that part are named") {
  const Scenario small = scenario("small", 1), big = scenario("big", 4);
  ScenarioRun a = runOf(small, {result("analytic:extended", 0.002, 10)});
  ScenarioRun b =
      runOf(big, {result("analytic:extended", 0.008, 40), result("physics", 0.0104, 40)});
  b.differences = {gap(0.30)};
  const RunAnswer ans = runAnswer({&a, &b});
  REQUIRE(ans.lines.size() == 4);
  CHECK_THAT(ans.lines[0], Contains("small: 2 mAh") && Contains("(the extended model)"));
  CHECK_THAT(ans.lines[1], Contains("big: 10.4 mAh") && Contains("(contact physics)"));
  // 30 % is beyond kModelsAgreeCharge: said, with the scenario and the gap.
  CHECK_THAT(ans.lines[2], Contains("part in charge on big (+30.0 %)"));
}
