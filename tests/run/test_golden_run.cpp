// Determinism, bit for bit: one standard run (worlds/square_sharp_corners.yaml on every backend)
// hashed and compared with the hash it gave when this test was written.
//
// What is hashed: each backend's summary figures (summary.json's "backends": times, distances,
// currents, charge, energy, the ledger, poses, verdicts, printed to round-trip precision) and the
// bytes of timeseries.csv. Neither holds the run folder's path, the scenario file's path or the
// wall time, so the hash does not depend on where the tree is checked out or when it runs.
//
// When this test fails, the numbers of a standard run changed. That is sometimes right (a model,
// a default or the log format changed on purpose), but the commit must say what changed and why
// the new numbers are the better ones; a change that was meant to leave the results alone has a
// bug. To regenerate: run `build/amrtwin_tests "golden*"`, read the new hash from the failure
// message and paste it into kGoldenHash below, in the same commit as the change and its reason.
#include <catch2/catch.hpp>
#include <cinttypes>
#include <cstdio>
#include <sstream>

#include "io/timeseries_csv.h"
#include "report/summary_json.h"
#include "run/run_scenario.h"
#include "scenario/scenario.h"

using namespace amr;

namespace {
// FNV-1a, 64 bit (Fowler, Noll, Vo): a fixed, portable byte hash; std::hash is neither.
std::uint64_t fnv1a(const std::string& bytes, std::uint64_t h = 0xcbf29ce484222325ULL) {
  for (unsigned char c : bytes) {
    h ^= c;
    h *= 0x100000001b3ULL;
  }
  return h;
}

std::string hex(std::uint64_t h) {
  char b[20];
  std::snprintf(b, sizeof b, "%016" PRIx64, h);
  return b;
}

// The hash of worlds/square_sharp_corners.yaml run by runScenario's default options (gcc,
// x86-64, Debian's Bullet 3.24). Changed from 54bc9c007eb759f1 by the wheel-speed targets solved
// on the robot's own wheel loads with a motor a wheel (analytic/skid_solution.h: five unknowns,
// an analytic Jacobian, instead of three by finite differences): on this centred robot the same
// targets in another rounding, the physics figures moving in their 10th digit (charge
// 0.002860229608209233 → ...08063859 Ah, 5e-11); the analytic backends' are unchanged. Changed
// from ad02ebdf16f24865 by the wheel-speed targets solved on each motor's whole law (its
// friction, regeneration and the wheels' rolling resistance and bearing drag in the one-voltage
// rows): on this centred robot front and rear part only under load transfer, the physics charge
// moving by 2.6e-10 (...08063859 → ...08815084 Ah); the analytic backends' are unchanged.
// Changed from 546a6a865fd4e71f by the chassis' lateral velocity as a state in the wheel-speed
// targets (m·dv_y/dt, skid_solution.h's lateral_dt_s): on this square's straights and in-place
// turns it is zero but for rounding, the physics charge moving by 7e-18 (...088150840 →
// ...088150766 Ah); the analytic backends' are unchanged.
// Changed from 225527600aa38ced by timeseries.csv's column names and wheel order, now the
// drive log's (yaw_rad, yaw_rate_rad_s, wheel_fl_rad_s, ... in fl, fr, rl, rr); figures unchanged.
// Changed again by the extended analytic plant's pose moving by the lateral velocity of its
// Coulomb solution at each step (loop/analytic_plant.h: the slide out of a tight corner, the
// pivot of a robot whose CoM is off its midline): on this centred robot's straights and in-place
// turns it is zero but for rounding, the extended backend ending 5.0e-6 m from the command's end
// (exactly zero where symmetry gives no slide and the step skips the solve); the physics figures
// are unchanged (charge ...088150766 Ah).
constexpr const char* kGoldenHash = "5aefb9a5f0c736c0";
}  // namespace

TEST_CASE("golden run: the sharp-cornered square gives the same figures and log, bit for bit") {
  const Scenario sc = loadScenario(AMRTWIN_SOURCE_DIR "/worlds/square_sharp_corners.yaml");
  const ScenarioRun run = runScenario(sc, RunOptions{});
  REQUIRE(run.results.size() == 4);  // analytic:paper, analytic:extended, physics, tracked
  std::ostringstream csv;
  writeTimeseriesCsv(csv, run.results);
  const std::uint64_t h = fnv1a(csv.str(), fnv1a(summaryJson(run).at("backends").dump()));
  INFO("figures and log hash " << hex(h) << "; see the comment at the top to regenerate");
  CHECK(hex(h) == kGoldenHash);
}
