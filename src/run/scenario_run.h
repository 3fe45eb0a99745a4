// What running a scenario gives (run/run_scenario.h): the chosen backends' results side by side
// on the same commanded profile, the paper's Simulink block on it, each physics run's differences
// from the other backends, the motor sizing and, when asked, the feasibility search. Typed
// results: io/ writes them, the report and the command line read them.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "results/run_result.h"
#include "run/feasibility.h"
#include "scenario/scenario.h"
#include "sizing/inverse_run.h"
#include "sizing/motor_sizing.h"

namespace amr {

struct RunOptions {
  std::vector<Variant> analytic_variants = {Variant::Paper, Variant::Extended};  // empty: none
  bool physics = true;          // open loop: the profile as commanded
  bool physics_tracked = true;  // with the pose tracker closing the loop on the robot's pose
  bool feasibility = false;  // the fastest motion limits the motors can follow (run/feasibility.h)
  bool time_series = true;   // false: no log rows, only the totals (RunConfig::log_time_series)
};

// A physics run against another backend's: the plants' difference, same controller.
struct BackendDifference {
  BackendId of, against;
  double duration_s = 0, charge_Ah = 0, charge_relative = 0, energy_Wh = 0, energy_relative = 0;
  double peak_motor_current_A = 0, paper_integrated_torque_relative = 0;
  double final_pose_distance_m = 0;  // between the two end poses
  double path_deviation_rms_of_m = 0, path_deviation_rms_against_m = 0;
};

// A warning (or note) of the scenario's verdict: one backend's (results/run_verdict.h), or the
// scenario's own (an undersized motor run anyway: backend empty).
struct ScenarioWarning {
  std::string backend;
  RunWarning warning;
};

struct ScenarioRun {
  const Scenario* scenario;
  std::vector<BackendResult> results;
  InverseTotals paper_block;  // eqs (16)-(21) on the commanded profile
  MotorSizing sizing;
  std::vector<BackendDifference> differences;
  std::optional<Feasibility> feasibility;
  std::vector<ScenarioWarning> warnings() const;  // empty: every run did what was asked
  std::vector<ScenarioWarning> notes() const;     // every backend's notes: not failures
};

}  // namespace amr
