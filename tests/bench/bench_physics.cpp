// Benchmark (not a test): contact physics at 1 kHz. "Full" is a run as `amrtwin run` makes it: four
// motors, four wheel controllers with feed-forward, the contact ledger, logging, plus both
// analytic variants alongside. "Bare" is stepSimulation alone on the same world, in the same
// process, with constant joint torques. Each repetition times both; with more than one, the
// median and the range of the repetitions are printed (the machine may be shared).
// Run: build/amrtwin_bench_physics [laps, default 10] [repetitions, default 1]
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "io/embedded.h"
#include "loop/analytic_backend.h"
#include "physics/bullet_robot.h"
#include "physics/physics_backend.h"
#include "scenario/scenario.h"

namespace {
// "median (min-max)" of the values.
void printSpread(const char* what, std::vector<double> x, double steps_per_s_per_x) {
  std::sort(x.begin(), x.end());
  const size_t n = x.size();
  const double median = n % 2 ? x[n / 2] : 0.5 * (x[n / 2 - 1] + x[n / 2]);
  std::printf("%-21s: %8.0f steps/s  %6.1fx real time  (%zu runs: %.1f-%.1fx)\n", what,
              median * steps_per_s_per_x, median, n, x.front(), x.back());
}
}  // namespace

int main(int argc, char** argv) {
  using Clock = std::chrono::steady_clock;
  auto seconds = [](Clock::time_point t0) {
    return std::chrono::duration<double>(Clock::now() - t0).count();
  };
  const int laps = argc > 1 ? std::atoi(argv[1]) : 10;
  const int repetitions = std::max(argc > 2 ? std::atoi(argv[2]) : 1, 1);
  amr::Scenario sc =
      amr::loadScenario(std::string(amr::kEmbeddedPrefix) + "worlds/square_rounded_corners.yaml");
  amr::Route route = sc.route;
  for (int k = 1; k < laps; ++k)
    for (size_t w = 1; w < sc.route.waypoints_m.size(); ++w)
      route.waypoints_m.push_back(sc.route.waypoints_m[w]);
  sc.run.profile = amr::buildProfile(route, sc.limits);
  const double sim_s = sc.run.profile.duration() + sc.run.physics.settle_s;
  const double steps = sim_s / sc.run.dt_s;

  std::vector<double> bare_x, physics_x, full_x;  // real-time ratios
  double iterations = 0;                          // solver iterations per step, bare run
  amr::BackendResult phys;
  for (int r = 0; r < repetitions; ++r) {
    auto t0 = Clock::now();
    {
      amr::BulletRobot robot(sc.run.robot, sc.run.floor, sc.run.physics, 9.81, sc.run.dt_s,
                             sc.run.start, sc.run.motor.rotor_inertia_kgm2);
      for (long s = 0; s < static_cast<long>(steps); ++s)
        robot.step({0.1, 0.1, 0.12, 0.12});  // gentle arc
      iterations = robot.meanSolverIterations();
    }
    const double bare = seconds(t0);
    t0 = Clock::now();
    phys = amr::runPhysics(sc.run);
    const double physics = seconds(t0);
    t0 = Clock::now();
    amr::RunConfig cfg = sc.run;
    for (amr::Variant v : {amr::Variant::Paper, amr::Variant::Extended}) {
      cfg.variant = v;
      amr::runAnalytic(cfg);
    }
    const double full = physics + seconds(t0);
    bare_x.push_back(sim_s / bare);
    physics_x.push_back(sim_s / physics);
    full_x.push_back(sim_s / full);
  }
  std::printf("%.0f steps (%.0f s simulated, %d laps of the rounded square)\n", steps, sim_s, laps);
  printSpread("bare stepSimulation", bare_x, 1 / sc.run.dt_s);
  printSpread("physics backend", physics_x, 1 / sc.run.dt_s);
  printSpread("full (+ analytic x2)", full_x, 1 / sc.run.dt_s);
  std::printf(
      "(physics charge %.5f Ah, ledger residual %.2e; %.1f solver iterations a step, "
      "bare)\n",
      phys.charge_Ah, phys.ledger.residualFraction(), iterations);
  return 0;
}
