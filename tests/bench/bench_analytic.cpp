// Benchmark (not a test): analytic-backend steps per second on one core. A "step" is one 1 ms
// step of the whole loop: profile, four wheel controllers with the inverse-model feed-forward,
// four exact motor integrations, eqs (14)-(15), kinematics, the energy ledger and the log. The log
// is decimated to 1 s (a shift's worth of rows) and, for comparison, to the scenarios' 10 ms.
// Run: build/amrtwin_bench [laps of the square]
#include <chrono>
#include <cstdio>
#include <cstdlib>

#include "loop/analytic_backend.h"
#include "results/log_spool.h"
#include "scenario/scenario.h"

int main(int argc, char** argv) {
  using Clock = std::chrono::steady_clock;
  const int laps = argc > 1 ? std::atoi(argv[1]) : 200;
  amr::Scenario sc = amr::loadScenario(amr::kDefaultScenario);
  // One long run: the square driven `laps` times in one profile (a shift's worth of laps).
  amr::Route route = sc.route;
  for (int k = 1; k < laps; ++k)
    for (size_t w = 1; w < sc.route.waypoints_m.size(); ++w)
      route.waypoints_m.push_back(sc.route.waypoints_m[w]);
  sc.run.profile = amr::buildProfile(route, sc.limits);
  const long steps = std::lround(sc.run.profile.duration() / sc.run.dt_s);
  for (double log_s : {1.0, 0.01})
    for (amr::Variant v : {amr::Variant::Paper, amr::Variant::Extended}) {
      sc.run.variant = v;
      sc.run.log_interval_s = log_s;
      const auto t0 = Clock::now();
      const amr::BackendResult r = amr::runAnalytic(sc.run);
      const double s = std::chrono::duration<double>(Clock::now() - t0).count();
      std::printf(
          "analytic:%-9s log every %4.2f s: %ld steps (%.0f s simulated) in %.3f s: %.2f M "
          "steps/s, "
          "%.0fx real time, log %ld rows (%zu in memory), charge %.4f Ah\n",
          amr::variantName(v), log_s, steps, sc.run.profile.duration(), s,
          static_cast<double>(steps) / s / 1e6, sc.run.profile.duration() / s,
          r.full_log ? r.full_log->size() : static_cast<long>(r.log.size()), r.log.size(),
          r.charge_Ah);
    }
  return 0;
}
