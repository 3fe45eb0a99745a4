#include "run/run_scenario.h"

#include <cmath>

#include "loop/analytic_backend.h"
#include "physics/physics_backend.h"

namespace amr {
namespace {

BackendDifference difference(const BackendResult& p, const BackendResult& a) {
  auto rel = [](double x, double ref) { return ref != 0 ? (x - ref) / ref : 0.0; };
  BackendDifference d;
  d.of = p.id;
  d.against = a.id;
  d.duration_s = p.duration_s - a.duration_s;
  d.charge_Ah = p.charge_Ah - a.charge_Ah;
  d.charge_relative = rel(p.charge_Ah, a.charge_Ah);
  d.energy_Wh = p.energy_Wh - a.energy_Wh;
  d.energy_relative = rel(p.energy_Wh, a.energy_Wh);
  d.peak_motor_current_A = p.peak_motor_current_A - a.peak_motor_current_A;
  d.paper_integrated_torque_relative =
      rel(p.paper_integrated_torque_Nms, a.paper_integrated_torque_Nms);
  d.final_pose_distance_m =
      std::hypot(p.final_pose.x_m - a.final_pose.x_m, p.final_pose.y_m - a.final_pose.y_m);
  d.path_deviation_rms_of_m = p.path_deviation_rms_m;
  d.path_deviation_rms_against_m = a.path_deviation_rms_m;
  return d;
}

}  // namespace

ScenarioRun runScenario(const Scenario& sc, const RunOptions& opt) {
  ScenarioRun run{&sc, {}, {}, sizeMotors(sc.run), {}, std::nullopt};
  RunConfig cfg = sc.run;
  cfg.log_time_series = opt.time_series;
  for (Variant v : opt.analytic_variants) {
    cfg.variant = v;
    run.results.push_back(runAnalytic(cfg));
  }
  cfg.variant = sc.run.variant;
  if (opt.physics) run.results.push_back(runPhysics(cfg));
  if (opt.physics_tracked) {
    cfg.pose_tracking = true;
    run.results.push_back(runPhysics(cfg));
  }
  run.paper_block = inverseOfProfile(
      sc.run.profile, sc.run.dt_s, lumpedAnalytic(sc.run, Variant::Paper), sc.run.motor,
      sc.run.driver, sc.run.drive, sc.run.paper_torque_constant_Nm_per_A);
  // Every other backend against each physics run; the tracked physics run against open-loop
  // physics once, not the reverse too.
  for (const auto& p : run.results) {
    if (!p.id.physics()) continue;
    for (const auto& a : run.results)
      if (&a != &p && !(a.id.physics() && !p.id.tracked))
        run.differences.push_back(difference(p, a));
  }
  if (opt.feasibility) run.feasibility = findFeasibility(sc);
  return run;
}

}  // namespace amr
