// The battery's energy balance on a shipped pack, and the battery and missions in whole runs (its
// closed forms on a cell of its own: test_battery_cell.cpp).
#include <catch2/catch.hpp>
#include <cmath>

#include "../io/temp_dir.h"
#include "battery/battery.h"
#include "io/battery_loader.h"
#include "loop/analytic_backend.h"
#include "physics/physics_backend.h"
#include "report/summary_json.h"
#include "run/run_scenario.h"
#include "scenario/scenario.h"

using namespace amr;

namespace {
constexpr double kDt_s = 1e-3;
// Energy across the battery, chemical = terminal + internal loss: the bound.
constexpr double kBatteryBalance = 1e-6;
// [W] The current is solved from V_t·I = P in closed form: the power delivered is P to rounding.
constexpr double kPowerRounding_W = 1e-9;
// [s] Each mission's drive and dwell end on the 1 ms step grid: three within two steps of the sum.
constexpr double kStepGrid_s = 2e-3;
// Missions on a closed route that ends at rest in its start pose repeat the same drive; only the
// wheel loops' integrators carry over from one to the next, a 0.1 % effect at most.
constexpr double kRepeatedMission = 1e-3;
// The standby energy summed step by step against P·t: rounding of the sum.
constexpr double kSumRounding = 1e-9;
// Empty: the cutoff voltage is reached within the last 1 % of the charge.
constexpr double kEmptySoc = 0.01;

RunOptions analyticOnly() {
  RunOptions o;
  o.physics = o.physics_tracked = false;
  return o;
}

// A scenario of the default robot with `battery` and `mission` sections, in `dir`.
std::string scenario(const test::TempDir& dir, const std::string& name, const std::string& route,
                     const std::string& limits, const std::string& extra) {
  return dir.write(name + ".yaml",
                   "name: " + name +
                       "\nrobot:\n  urdf: " AMRTWIN_SOURCE_DIR
                       "/urdf/amr_skid4.urdf\n  motor: " AMRTWIN_SOURCE_DIR
                       "/urdf/motors/pololu_37d_12v_50to1.yaml\n  viscous_N_s_per_m: 0.2\n"
                       "route:\n  strategy: sharp\n  waypoints_m: " +
                       route + "\nlimits: " + limits + "\n" + extra);
}
}  // namespace

TEST_CASE(
    "battery: chemical energy = terminal energy + internal loss, discharge and regeneration") {
  BatteryParams p = loadBatteryFile(batteryPresetPath("agm_12v5ah_np"));  // two RC pairs, η 0.9
  Battery b(p, 0, kDt_s);
  double chemical = 0, terminal = 0, loss = 0, input = 0, worst_power_W = 0;
  for (long k = 0; k < 200000; ++k) {
    const double t = static_cast<double>(k) * kDt_s;
    const double P = 40 * std::sin(0.7 * t) + 15 * std::cos(3.1 * t) + 10;  // draws and returns
    const BatteryStep s = b.step(P);
    worst_power_W = std::max(worst_power_W, std::abs(s.V_terminal_V * s.I_A - P));
    chemical += s.chemical_J;
    terminal += s.V_terminal_V * s.I_A * kDt_s;
    loss += s.heat_J + s.polarisation_J + s.charge_loss_J;
    input += std::abs(s.chemical_J);
  }
  CHECK(worst_power_W < kPowerRounding_W);  // the terminals deliver the power asked, every step
  CHECK(loss > 0);
  CHECK(std::abs(chemical - terminal - loss) <= kBatteryBalance * input);
}

TEST_CASE("battery: `battery: ideal` gives today's run, byte for byte") {
  const test::TempDir dir("battery-ideal");
  const std::string route = "[[0, 0], [1, 0], [1, 1]]";
  const std::string limits = "{v_max_m_s: 0.3, a_max_m_s2: 0.5, w_max_rad_s: 2.7}";
  const Scenario a = loadScenario(scenario(dir, "same", route, limits, ""));
  const Scenario b = loadScenario(scenario(dir, "same", route, limits, "battery: ideal\n"));
  CHECK(summaryJson(runScenario(a, analyticOnly())).dump() ==
        summaryJson(runScenario(b, analyticOnly())).dump());
}

TEST_CASE("battery: a nearly empty pack saturates the motors where a full one does not") {
  const test::TempDir dir("battery-tired");
  const std::string route = "[[0, 0], [8, 0]]";
  const std::string limits = "{v_max_m_s: 1.0, a_max_m_s2: 0.5, w_max_rad_s: 2.7}";
  for (const bool physics : {false, true}) {
    for (const double soc : {1.0, 0.03}) {
      const Scenario sc = loadScenario(scenario(dir, "tired", route, limits,
                                                "battery: {preset: nmc_3s2p_samsung25r, "
                                                "initial_soc: " +
                                                    std::to_string(soc) + "}\n"));
      RunConfig cfg = sc.run;
      cfg.variant = Variant::Extended;
      const BackendResult r = physics ? runPhysics(cfg) : runAnalytic(cfg);
      INFO("physics " << physics << ", SoC " << soc << ", lowest voltage "
                      << r.battery.min_voltage_V);
      bool voltage = false;
      for (const auto& s : r.saturation) voltage = voltage || s.kind == "voltage";
      CHECK(voltage == (soc < 0.5));
      CHECK(std::abs(r.ledger.batteryResidual_J()) <=
            kBatteryBalance * r.ledger.battery_chemical_J);
    }
  }
}

TEST_CASE("missions: repeat N counts N, until_soc stops at the first mission below it") {
  const test::TempDir dir("battery-missions");
  const std::string route = "[[0, 0], [1, 0], [1, 1], [0, 1], [0, 0]]";
  const std::string limits = "{v_max_m_s: 0.3, a_max_m_s2: 0.5, w_max_rad_s: 2.7}";
  {
    const Scenario sc = loadScenario(
        scenario(dir, "three", route, limits, "mission: {repeat: 3, dwell_s: 2, standby_W: 4}\n"));
    const BackendResult r = runAnalytic(sc.run);
    CHECK(r.battery.missions_completed == 3);
    REQUIRE(r.battery.missions.size() == 3);
    CHECK(r.duration_s == Approx(3 * (sc.run.profile.duration() + 2)).margin(kStepGrid_s));
    // The closed route ends in its start pose, so every mission draws the same energy.
    const auto& m = r.battery.missions;
    CHECK(m[2].energy_Wh - m[1].energy_Wh == Approx(m[0].energy_Wh).epsilon(kRepeatedMission));
    CHECK(r.ledger.standby_J == Approx(4 * r.duration_s).epsilon(kSumRounding));
  }
  {
    const Scenario sc = loadScenario(
        scenario(dir, "until", route, limits,
                 "battery: {preset: lifepo4_4s2p_a123, capacity_Ah: 0.02}\n"
                 "mission: {until_soc: 0.5, dwell_s: 1, standby_W: 2, max_duration_s: 3600}\n"));
    RunConfig cfg = sc.run;
    cfg.variant = Variant::Extended;
    const BackendResult r = runAnalytic(cfg);
    const auto& m = r.battery.missions;
    REQUIRE(m.size() >= 2);
    CHECK(m.back().soc <= 0.5);
    CHECK(m[m.size() - 2].soc > 0.5);
    CHECK(r.battery.missions_completed == static_cast<int>(m.size()));
    CHECK_FALSE(r.battery.emptied);
  }
}

TEST_CASE("missions: until_empty ends when the pack is empty, mid-mission") {
  const test::TempDir dir("battery-empty");
  const Scenario sc = loadScenario(
      scenario(dir, "empty", "[[0, 0], [1, 0], [1, 1], [0, 1], [0, 0]]",
               "{v_max_m_s: 0.3, a_max_m_s2: 0.5, w_max_rad_s: 2.7}",
               "battery: {preset: lifepo4_4s2p_a123, capacity_Ah: 0.02}\n"
               "mission: {repeat: until_empty, standby_W: 2, max_duration_s: 3600}\n"));
  RunConfig cfg = sc.run;
  cfg.variant = Variant::Extended;
  const BackendResult r = runAnalytic(cfg);
  CHECK(r.battery.emptied);
  CHECK(r.battery.time_to_empty_s == Approx(r.duration_s));
  CHECK(r.battery.soc_end < kEmptySoc);
  CHECK(r.battery.missions_completed >= 1);
}
