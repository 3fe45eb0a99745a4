// Benchmark (not a test): contact physics at 1 kHz. "Full" is a run as `amrtwin run` makes it: four
// motors, four wheel controllers with feed-forward, the contact ledger, logging, plus both
// analytic variants alongside. "Bare" is stepSimulation alone on the same world, in the same
// process, with constant joint torques. Run: build/amrtwin_bench_physics [laps]
#include <chrono>
#include <cstdio>
#include <cstdlib>

#include "io/embedded.h"
#include "physics/bullet_robot.h"
#include "physics/physics_backend.h"
#include "scenario/scenario.h"
#include "sim/analytic_backend.h"

int main(int argc, char** argv) {
  using Clock = std::chrono::steady_clock;
  auto seconds = [](Clock::time_point t0) {
    return std::chrono::duration<double>(Clock::now() - t0).count();
  };
  const int laps = argc > 1 ? std::atoi(argv[1]) : 10;
  amr::Scenario sc =
      amr::loadScenario(std::string(amr::kEmbeddedPrefix) + "worlds/square_rounded_corners.yaml");
  amr::Route route = sc.route;
  for (int k = 1; k < laps; ++k)
    for (size_t w = 1; w < sc.route.waypoints_m.size(); ++w)
      route.waypoints_m.push_back(sc.route.waypoints_m[w]);
  sc.run.profile = amr::buildProfile(route, sc.limits);
  const double sim_s = sc.run.profile.duration() + sc.run.physics.settle_s;
  const double steps = sim_s / sc.run.dt_s;

  auto t0 = Clock::now();
  {
    amr::BulletRobot robot(sc.run.robot, sc.run.floor, sc.run.physics, 9.81, sc.run.dt_s,
                           sc.run.start, sc.run.motor.rotor_inertia_kgm2);
    for (long s = 0; s < static_cast<long>(steps); ++s)
      robot.step({0.1, 0.1, 0.12, 0.12});  // gentle arc
  }
  const double bare = seconds(t0);
  t0 = Clock::now();
  const amr::BackendResult phys = amr::runPhysics(sc.run);
  const double physics = seconds(t0);
  t0 = Clock::now();
  for (amr::Variant v : {amr::Variant::Paper, amr::Variant::Extended}) {
    sc.run.analytic.variant = v;
    amr::runAnalytic(sc.run);
  }
  const double analytic = seconds(t0);
  const double full = physics + analytic;
  std::printf("%.0f steps (%.0f s simulated, %d laps of the rounded square)\n", steps, sim_s, laps);
  std::printf("bare stepSimulation : %8.0f steps/s  %6.1fx real time\n", steps / bare,
              sim_s / bare);
  std::printf("physics backend     : %8.0f steps/s  %6.1fx real time\n", steps / physics,
              sim_s / physics);
  std::printf("full (+ analytic x2): %8.0f steps/s  %6.1fx real time, overhead over bare %.1f%%\n",
              steps / full, sim_s / full, 100 * (full / bare - 1));
  std::printf("(physics charge %.5f Ah, ledger residual %.2e)\n", phys.charge_Ah,
              phys.ledger.residualFraction());
  return 0;
}
