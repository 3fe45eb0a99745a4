#include <catch2/catch.hpp>

#include "common/input_error.h"
#include "sweep/sweep.h"
#include "sweep/sweep_table.h"

using namespace amr;

TEST_CASE("value lists and grids") {
  const auto v = parseValues("0.1:0.3:3");
  REQUIRE(v.size() == 3);
  CHECK(v[1] == Approx(0.2));
  CHECK(v[2] == 0.3);  // the end is exact
  CHECK(parseValues("1,2.5,4") == std::vector<double>{1, 2.5, 4});
  CHECK_THROWS_AS(parseValues("1:2"), std::invalid_argument);
  CHECK_THROWS_AS(parseValues("a,b"), std::invalid_argument);
  CHECK_THROWS_AS(sweepParam("speed"), std::invalid_argument);
  const auto cases =
      sweepCases({{sweepParam("payload"), {0, 5}}, {sweepParam("cruise_speed"), {0.2, 0.3, 0.4}}});
  REQUIRE(cases.size() == 6);
  CHECK(cases[4].values == std::vector<double>{5, 0.3});
  const auto s1 = shardOf(cases, 1, 4), s4 = shardOf(cases, 4, 4);
  CHECK(s1.size() == 2);
  CHECK(s4.size() == 1);
  CHECK(s4[0].index == 3);
}

TEST_CASE("battery presets are swept by name, and the CSV shows the names") {
  const auto v =
      parseAxisValues(*sweepParam("battery_preset"), "nmc_3s2p_samsung25r,agm_12v5ah_np");
  CHECK(v == std::vector<double>{2, 0});  // indices in batteryPresetNames() (alphabetical) order
  CHECK(axisValueText(*sweepParam("battery.preset"), 1) == "lifepo4_4s2p_a123");
  CHECK(axisValueText(*sweepParam("payload"), 1) == "1");
  for (const char* bad :
       {"1", "lifepo4", "agm_12v5ah_np,", "", "agm_12v5ah_np,,nmc_3s2p_samsung25r"})
    CHECK_THROWS_WITH(parseAxisValues(*sweepParam("battery_preset"), bad),
                      Catch::Contains("agm_12v5ah_np, lifepo4_4s2p_a123, nmc_3s2p_samsung25r"));
  const std::string csv =
      "case,battery.preset,path_length_m,x.Wh_per_m\n0,nmc_3s2p_samsung25r,4,1\n";
  const SweepTable t = parseSweepCsv(csv, "t");
  CHECK(t.rows.at(0).at(1) == 2);
  CHECK(sweepTableCsv(t) == csv);
  CHECK_THROWS_WITH(parseSweepCsv("case,battery.preset,path_length_m\n0,2,4\n", "t"),
                    Catch::Contains("t:2: 'battery.preset': expected one of its choices"));
}

TEST_CASE("a sweep obeys physics: more payload, more charge, on every backend") {
  const Scenario sc = loadScenario(AMRTWIN_SOURCE_DIR "/worlds/square_rounded_corners.yaml");
  const std::vector<SweepAxis> axes{{sweepParam("payload"), {0, 4, 8}}};
  const auto rows = runSweep(sc, axes, sweepCases(axes), SweepBackends{}, 2, nullptr);
  REQUIRE(rows.size() == 3);
  for (size_t b = 0; b < rows[0].results.size(); ++b) {
    INFO(rows[0].results[b].backend);
    CHECK(rows[1].results[b].charge_Ah > rows[0].results[b].charge_Ah);
    CHECK(rows[2].results[b].charge_Ah > rows[1].results[b].charge_Ah);
  }
}

TEST_CASE("threads do not change a sweep's results") {
  const Scenario sc = loadScenario(AMRTWIN_SOURCE_DIR "/worlds/square_sharp_corners.yaml");
  const std::vector<SweepAxis> axes{{sweepParam("cruise_speed"), {0.2, 0.3, 0.4}}};
  const auto one = runSweep(sc, axes, sweepCases(axes), SweepBackends{}, 1, nullptr);
  const auto two = runSweep(sc, axes, sweepCases(axes), SweepBackends{}, 2, nullptr);
  CHECK(sweepTableCsv(sweepTable(axes, one)) == sweepTableCsv(sweepTable(axes, two)));
}

TEST_CASE("a sweep's table is the table its CSV reads back as, bit for bit") {
  // What makes a sweep run whole byte-equal to one merged from its shards' CSVs.
  const Scenario sc = loadScenario(AMRTWIN_SOURCE_DIR "/worlds/square_sharp_corners.yaml");
  const std::vector<SweepAxis> axes{{sweepParam("cruise_speed"), {0.2, 0.35}}};
  const SweepTable t = sweepTable(
      axes, runSweep(sc, axes, sweepCases(axes), SweepBackends{true, false}, 1, nullptr));
  const SweepTable back = parseSweepCsv(sweepTableCsv(t), "sweep.csv");
  CHECK(back.columns == t.columns);
  CHECK(back.rows == t.rows);
}

TEST_CASE("cases start longest first but come back in case order") {
  const Scenario sc = loadScenario(AMRTWIN_SOURCE_DIR "/worlds/square_sharp_corners.yaml");
  const std::vector<SweepAxis> axes{{sweepParam("cruise_speed"), {0.5, 0.2, 0.3}}};
  const auto rows = runSweep(sc, axes, sweepCases(axes), SweepBackends{true, false}, 2, nullptr);
  REQUIRE(rows.size() == 3);
  for (int i = 0; i < 3; ++i) CHECK(rows[i].c.index == i);
  CHECK(rows[1].results[0].duration_s > rows[2].results[0].duration_s);
}

TEST_CASE("values a scenario cannot take are refused before any case runs") {
  const Scenario sharp = loadScenario(AMRTWIN_SOURCE_DIR "/worlds/square_sharp_corners.yaml");
  const std::vector<SweepAxis> radius{{sweepParam("corner_radius"), {0.1, 0.2}}};
  CHECK_THROWS_AS(runSweep(sharp, radius, sweepCases(radius), SweepBackends{}, 1, nullptr),
                  InputError);
  const std::vector<SweepAxis> negative{{sweepParam("payload"), {-3}}};
  CHECK_THROWS_AS(runSweep(sharp, negative, sweepCases(negative), SweepBackends{}, 1, nullptr),
                  InputError);
}

TEST_CASE("merging refuses shards that do not fit together") {
  const std::string a =
      "case,robot.payload_kg,path_length_m,x.Wh_per_m,x.saturated\n0,0,4,1,0\n2,4,4,2,0\n";
  const std::string b = "case,robot.payload_kg,path_length_m,x.Wh_per_m,x.saturated\n1,2,4,0.5,0\n";
  const SweepTable m = mergeSweeps({{"a", parseSweepCsv(a, "a")}, {"b", parseSweepCsv(b, "b")}});
  REQUIRE(m.rows.size() == 3);
  CHECK(m.rows[1][1] == 2);
  CHECK(optimumRow(m, "x") == 1);
  CHECK_THROWS_AS(mergeSweeps({{"a", parseSweepCsv(a, "a")}, {"a2", parseSweepCsv(a, "a2")}}),
                  InputError);
  CHECK_THROWS_AS(parseSweepCsv("case,path_length_m\n0,abc\n", "bad"), InputError);
}

TEST_CASE("a case that missed its goal is marked and is never the optimum", "[verdict]") {
  // The 44 kg test robot with the bundled motor cannot turn: it misses its goal (the sweep runs
  // it; only `amrtwin run` refuses an undersized motor). The default robot does not.
  for (const auto& [file, missed] :
       {std::pair{std::string(AMRTWIN_SOURCE_DIR "/tests/sizing/heavy_square.yaml"), 1.0},
        std::pair{std::string(AMRTWIN_SOURCE_DIR "/worlds/square_sharp_corners.yaml"), 0.0}}) {
    INFO(file);
    const Scenario sc = loadScenario(file);
    const std::vector<SweepAxis> axes{{sweepParam("payload"), {0}}};
    const auto rows = runSweep(sc, axes, sweepCases(axes), SweepBackends{true, false}, 1, nullptr);
    const SweepTable t = sweepTable(axes, rows);
    for (const char* b : {"analytic:paper", "analytic:extended"}) {
      const int col = t.column(std::string(b) + ".goal_missed");
      REQUIRE(col >= 0);
      CHECK(t.rows[0][col] == missed);
      CHECK(optimumRow(t, b) == (missed != 0 ? -1 : 0));
    }
  }
  // A pack that empties before the missions asked are done missed its goal; emptying on a shift
  // asked to run until empty is what was asked (0.1 Ah empties in the third mission).
  // A sweep resolves each case from the scenario's spec: the repeat count is set there.
  ScenarioSpec spec = loadScenario(AMRTWIN_SOURCE_DIR "/worlds/shift_route_sharp.yaml");
  const std::vector<SweepAxis> tiny{{sweepParam("battery_capacity"), {0.1}}};
  for (const int repeat : {0, 5}) {
    INFO("mission.repeat " << repeat);
    spec.given_run.mission.repeat = repeat;
    const Scenario shift = resolve(spec);
    const SweepTable t = sweepTable(
        tiny, runSweep(shift, tiny, sweepCases(tiny), SweepBackends{true, false}, 1, nullptr));
    const int col = t.column("analytic:extended.goal_missed");
    REQUIRE(col >= 0);
    CHECK(t.rows[0][t.column("analytic:extended.emptied")] == 1);
    CHECK(t.rows[0][col] == (repeat > 0 ? 1 : 0));
  }
  // A pack too small for one mission: its Wh per metre of a part-mission is no figure to rank.
  spec.given_run.mission.repeat = 0;
  const Scenario shift = resolve(spec);
  const std::vector<SweepAxis> none{{sweepParam("battery_capacity"), {0.001}}};
  const SweepTable t = sweepTable(
      none, runSweep(shift, none, sweepCases(none), SweepBackends{true, false}, 1, nullptr));
  CHECK(t.rows[0][t.column("analytic:extended.missions")] == 0);
  CHECK(t.rows[0][t.column("analytic:extended.goal_missed")] == 1);
  const std::string csv =
      "case,robot.payload_kg,path_length_m,x.Wh_per_m,x.saturated,x.goal_missed\n0,0,4,1,0,1\n1,2,"
      "4,2,0,"
      "0\n";
  CHECK(optimumRow(parseSweepCsv(csv, "c"), "x") == 1);  // the lower Wh of case 0 missed its goal
}

TEST_CASE("a case the floor cannot carry is marked missed and is never the optimum", "[verdict]") {
  // On a floor without friction the analytic models still drive the square, at the least energy;
  // their traction check marks it (results/traction_check.h).
  const Scenario sc = loadScenario(AMRTWIN_SOURCE_DIR "/worlds/square_sharp_corners.yaml");
  const std::vector<SweepAxis> axes{{sweepParam("floor_friction"), {1e-9, 1}}};
  const SweepTable t = sweepTable(
      axes, runSweep(sc, axes, sweepCases(axes), SweepBackends{true, false}, 1, nullptr));
  for (const char* b : {"analytic:paper", "analytic:extended"}) {
    INFO(b);
    const int missed = t.column(std::string(b) + ".goal_missed");
    REQUIRE(missed >= 0);
    CHECK(t.rows[0][missed] == 1);
    CHECK(t.rows[1][missed] == 0);
    CHECK(optimumRow(t, b) == 1);
  }
}

TEST_CASE("an optimum whose lead is below the models' disagreement is within noise") {
  // Three speeds; physics ranks 0.8 lowest by 0.02 Wh/m over 0.6, but the extended model and
  // physics differ by 0.05 Wh/m at 0.6: the two cases cannot be told apart. At 1.0 the lead is
  // 1 Wh/m against a spread of 0.01: distinct.
  const std::string head =
      "case,limits.v_max_m_s,path_length_m,analytic:extended.Wh_per_m,physics.Wh_per_m\n";
  const SweepTable close = parseSweepCsv(head + "0,0.6,4,1.07,1.02\n1,0.8,4,1.0,1.0\n", "c");
  const OptimumMargin m = optimumMargin(close, "physics");
  CHECK(m.best == 1);
  CHECK(m.runner_up == 0);
  CHECK(m.lead_Wh_per_m == Approx(0.02));
  CHECK(m.spread_Wh_per_m == Approx(0.05));
  CHECK(m.compared);
  CHECK(m.within_noise);
  const SweepTable clear = parseSweepCsv(head + "0,0.6,4,2.01,2.0\n1,0.8,4,1.0,1.0\n", "d");
  CHECK_FALSE(optimumMargin(clear, "physics").within_noise);
  // One backend: nothing to compare with, so no claim either way.
  const SweepTable alone = parseSweepCsv(
      "case,limits.v_max_m_s,path_length_m,physics.Wh_per_m\n0,0.6,4,1.02\n1,0.8,4,1\n", "e");
  CHECK_FALSE(optimumMargin(alone, "physics").compared);
  CHECK_FALSE(optimumMargin(alone, "physics").within_noise);
  // A single valid case has no runner-up.
  CHECK(optimumMargin(parseSweepCsv(head + "0,0.6,4,1,1\n", "f"), "physics").runner_up == -1);
}
