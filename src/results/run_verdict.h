// Did the run do what was asked? A run that failed says so: its warnings are listed in the
// summary (`verdict`), under the terminal table and in the report, and `--strict` makes them exit
// status 3. The checks, each scaled to the robot:
//  - motor saturation: a motor sat at its voltage or current limit (the controller could not
//    give the torque the plan asked; the figures are those of another motion than commanded)
//    long enough for the route to see it (kSaturationVisibleShare); a momentary touch is a note
//    with its duration;
//  - goal missed: the end pose is farther from the commanded end pose than half the robot's
//    larger footprint side (max(wheelbase, track)/2) or kGoalHeadingTolerance_rad;
//  - time-out: the run's time (the commanded duration) ran out with the robot still moving:
//    at its end speed it would leave the goal tolerance within kTimeOutHorizon_s;
//  - traction exceeded (analytic backends): the profile asks more force or yaw moment than the
//    floor's friction can give (results/traction_check.h); the model drove it, a robot cannot: the
//    run is not believed to arrive;
//  - battery empty: the pack's charge ran out, it stayed below its cutoff voltage, or it
//    collapsed, before the run's end (RunAccumulator sets BatteryReport::emptied). Goal missed
//    and time-out describe the end of what was commanded, which such a run never reached: they
//    are not judged for it. A run asked to drive until the pack is empty (mission `repeat:
//    until_empty` without `until_soc`) did what was asked when its pack ran out: a note, not a
//    warning; so did a run whose asked drives were all delivered (the pack empty in the last
//    dwell), whose end is judged as any run's. A run of `repeat: N` missions, one until a state
//    of charge, or one without a mission, whose pack emptied before its drive was delivered is a
//    warning; so is a collapse (the drive asked for more power than the pack can give).
// Notes are printed and listed as warnings are, but do not fail the run (`--strict`).
// Beside them, the achieved figures next to the commanded ones: the arrival time (from when on
// the robot stayed within the goal tolerance to the end; none if it ended outside) and the
// distance driven against the profile's path length.
#pragma once

#include <string>
#include <vector>

#include "common/units.h"
#include "model/robot_model.h"
#include "trajectory/profile.h"

namespace amr {

struct RunConfig;
struct BackendResult;

// A route that ends where it began (the square) ends "at the goal" for a robot that never moved:
// a run that drove less than this fraction of the commanded path length missed its goal. Half:
// far beyond what slip or the controller's lag take off a route that was followed.
constexpr double kMinDrivenFraction = 0.5;

// Half the larger side of the wheel footprint: a pose error the size of the robot itself.
constexpr double kGoalPositionFraction = 0.5;
// A heading error a user sees at a glance on a docking station, beyond the ±1-2° that a skid-steer
// robot's odometry-free open-loop corners leave on the paper's experiments.
constexpr double kGoalHeadingTolerance_rad = degToRad(5.0);
// At rest: the end speed would not carry the robot out of the tolerance within this time.
constexpr double kTimeOutHorizon_s = 1.0;

struct GoalTolerance {
  double position_m = 0;   // [m]
  double heading_rad = 0;  // [rad]
};
GoalTolerance goalTolerance(const RobotModel& robot);

struct RunWarning {
  // "motor_saturation", "goal_missed", "traction_exceeded", "time_out", "battery_empty",
  // "undersized_motor"
  std::string kind;
  std::string message;
};

// A motor at a limit is a failure when the route would see it. An interval no longer than a
// control period (the run's dt: the loop's next step already answers it) costs nothing; the
// others cost what the distance and the heading difference to the commanded pose grew within
// them (SaturationInterval::error_growth_m, heading_growth_rad), summed over the run. Below this
// share of the goal's position tolerance the saturation is a note with its duration, not a warning:
// a tenth, an error the goal check would not tell from the slip and the loop's lag beside it.
constexpr double kSaturationVisibleShare = 0.1;

struct SaturationCost {
  double limited_s = 0;           // [s] the time at least one motor was limited
  double error_growth_m = 0;      // [m] summed over the intervals longer than a control period
  double heading_growth_rad = 0;  // [rad] the same for the heading
  double visible_m = 0;           // [m] kSaturationVisibleShare of the goal's position tolerance
  double visible_rad = 0;         // [rad] and of its heading tolerance
  bool seen() const { return error_growth_m >= visible_m || heading_growth_rad >= visible_rad; }
};
SaturationCost saturationCost(const RunConfig& cfg, const BackendResult& r);

const char* wheelName(int wheel);  // "front_left", ... (robot_model.h's order)

// Fills r.commanded_*, and r.warnings and r.notes from r's saturation, battery, end pose, end
// speeds and arrival.
void judgeRun(const RunConfig& cfg, BackendResult& r);

}  // namespace amr
