// Benchmark (not a test): amrtwin's contact physics against MuJoCo (Debian 12's libmujoco-dev,
// 2.2.2) on the same robot, the same laps of the sharp square, the same 1 ms step, one thread.
// "amrtwin full" is a run as `amrtwin run` makes it (Bullet with amrtwin's solver, motors,
// controllers, ledger, log, both analytic variants alongside); "mujoco loop" is MuJoCo's mj_step
// behind the same Plant seam in the same closed loop (the engine alone differs); "bare" is each
// engine's step alone with constant wheel torques. Rounds alternate the order; times are the
// thread's CPU time (the machine may be shared), so the ratios are paired by round.
// Run: build-mujoco/amrtwin_bench_mujoco [laps, default 4] [rounds, default 3]
//      build-mujoco/amrtwin_bench_mujoco --only amrtwin|mujoco [laps]   (one run, for callgrind)
// tools/bench_mujoco.sh builds it and runs both.
#include <mujoco/mujoco.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <vector>

#include "io/embedded.h"
#include "loop/analytic_backend.h"
#include "loop/closed_loop.h"
#include "mujoco_plant.h"
#include "physics/bullet_robot.h"
#include "physics/physics_backend.h"
#include "scenario/scenario.h"

using namespace amr;

namespace {

double cpuSeconds() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

double median(std::vector<double> x) {
  std::sort(x.begin(), x.end());
  const size_t n = x.size();
  return n % 2 ? x[n / 2] : 0.5 * (x[n / 2 - 1] + x[n / 2]);
}

Scenario laps(int n) {
  Scenario sc = loadScenario(std::string(kEmbeddedPrefix) + "worlds/square_sharp_corners.yaml");
  Route route = sc.route;
  for (int k = 1; k < n; ++k)
    for (size_t w = 1; w < sc.route.waypoints_m.size(); ++w)
      route.waypoints_m.push_back(sc.route.waypoints_m[w]);
  sc.run.profile = buildProfile(route, sc.limits);
  return sc;
}

BackendResult amrtwinFull(const RunConfig& run) {
  BackendResult phys = runPhysics(run);
  RunConfig cfg = run;
  for (Variant v : {Variant::Paper, Variant::Extended}) {
    cfg.variant = v;
    runAnalytic(cfg);
  }
  return phys;
}

BackendResult mujocoLoop(const RunConfig& run) {
  const std::unique_ptr<Plant> plant = makeMujocoPlant(run);
  return runClosedLoop(run, *plant, physicsSetup(run));
}

// Each engine's step alone, `steps` of them under a gentle arc's constant torques [N·m].
constexpr std::array<double, kWheels> kArcTorques_Nm{0.1, 0.1, 0.12, 0.12};
void bareBullet(const RunConfig& run, long steps) {
  BulletRobot robot(run.robot, run.floor, run.physics, run.world.gravity_m_s2, run.dt_s, run.start,
                    run.motor.rotor_inertia_kgm2);
  for (long s = 0; s < steps; ++s) robot.step(kArcTorques_Nm);
}
void bareMujoco(const RunConfig& run, long steps) {
  const std::unique_ptr<Plant> plant = makeMujocoPlant(run);
  for (long s = 0; s < steps; ++s) plant->step(kArcTorques_Nm);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc > 2 && std::strcmp(argv[1], "--only") == 0) {
    const Scenario sc = laps(argc > 3 ? std::atoi(argv[3]) : 1);
    const BackendResult r =
        std::strcmp(argv[2], "mujoco") == 0 ? mujocoLoop(sc.run) : amrtwinFull(sc.run);
    std::printf("%s: charge %.6f Ah\n", argv[2], r.charge_Ah);
    return 0;
  }
  const int n_laps = argc > 1 ? std::max(std::atoi(argv[1]), 1) : 4;
  const int rounds = argc > 2 ? std::max(std::atoi(argv[2]), 1) : 3;
  const Scenario sc = laps(n_laps);
  const double sim_s = sc.run.profile.duration() + sc.run.physics.settle_s;
  const long steps = std::lround(sim_s / sc.run.dt_s);
  std::printf(
      "MuJoCo %d against amrtwin (Bullet %d), %d laps of the sharp square: %.1f s "
      "simulated, %ld steps of %.0f ms\n",
      mj_version(), BT_BULLET_VERSION, n_laps, sim_s, steps, 1e3 * sc.run.dt_s);
  std::vector<double> full_x, mj_x, bare_bt_x, bare_mj_x, ratio_full, ratio_bare;
  BackendResult a, m;
  for (int r = 0; r < rounds; ++r) {
    double t_full = 0, t_mj = 0, t_bbt = 0, t_bmj = 0;
    for (int k = 0; k < 2; ++k) {
      const bool amrtwin_first = (r % 2 == 0) == (k == 0);
      double t0 = cpuSeconds();
      if (amrtwin_first) {
        a = amrtwinFull(sc.run);
        t_full = cpuSeconds() - t0;
        t0 = cpuSeconds();
        bareBullet(sc.run, steps);
        t_bbt = cpuSeconds() - t0;
      } else {
        m = mujocoLoop(sc.run);
        t_mj = cpuSeconds() - t0;
        t0 = cpuSeconds();
        bareMujoco(sc.run, steps);
        t_bmj = cpuSeconds() - t0;
      }
    }
    full_x.push_back(sim_s / t_full);
    mj_x.push_back(sim_s / t_mj);
    bare_bt_x.push_back(sim_s / t_bbt);
    bare_mj_x.push_back(sim_s / t_bmj);
    ratio_full.push_back(t_mj / t_full);
    ratio_bare.push_back(t_bmj / t_bbt);
  }
  std::printf("real-time factors (thread CPU time, median of %d rounds):\n", rounds);
  std::printf("  amrtwin full run           %7.1fx   bare Bullet step   %7.1fx\n", median(full_x),
              median(bare_bt_x));
  std::printf("  MuJoCo in amrtwin's loop   %7.1fx   bare mj_step       %7.1fx\n", median(mj_x),
              median(bare_mj_x));
  std::printf(
      "paired ratio amrtwin / MuJoCo (>1: amrtwin faster): full run against MuJoCo in "
      "the same loop %.2f, bare steps %.2f\n",
      median(ratio_full), median(ratio_bare));
  const double dx = a.final_pose.x_m - m.final_pose.x_m, dy = a.final_pose.y_m - m.final_pose.y_m;
  std::printf(
      "the two engines' results: charge %.5f | %.5f mAh (%+.2f %%), end pose %.1f mm and "
      "%.2f deg apart, peak motor current %.3f | %.3f A\n",
      1e3 * a.charge_Ah, 1e3 * m.charge_Ah, 100 * (m.charge_Ah / a.charge_Ah - 1),
      1e3 * std::hypot(dx, dy),
      180 / M_PI * std::remainder(a.final_pose.theta_rad - m.final_pose.theta_rad, 2 * M_PI),
      a.peak_motor_current_A, m.peak_motor_current_A);
  return 0;
}
