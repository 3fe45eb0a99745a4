// The run's schedule, shared by every backend: the commanded profile is one mission, driven from
// its start again after each mission's dwell at rest, until the missions are done, the time bound
// is reached or the battery is empty. A single run is one mission without a dwell.
#pragma once

#include <cmath>

#include "config/run_config.h"
#include "trajectory/profile.h"

namespace amr {

class MissionClock {
 public:
  explicit MissionClock(const RunConfig& cfg)
      : cfg_(cfg),
        cursor_(cfg.profile),
        drive_steps_(std::lround(cfg.profile.duration() / cfg.dt_s)),
        period_steps_(drive_steps_ +
                      (cfg.mission.enabled ? std::lround(cfg.mission.dwell_s / cfg.dt_s) : 0)),
        max_steps_(cfg.mission.repeat > 0 ? cfg.mission.repeat * period_steps_
                                          : std::lround(cfg.mission.max_duration_s / cfg.dt_s)) {}

  // Prepares step s (steps are taken in order); false when the run ends before it. `empty`: the
  // battery reached its cutoff; `soc`: its state of charge (with a model).
  bool begin(long s, bool empty, double soc) {
    if (empty || s >= max_steps_) return false;
    const long j = s - mission_ * period_steps_;  // the step within the mission
    if (j == period_steps_) {                     // a mission and its dwell are over
      ++mission_;
      if (cfg_.mission.repeat == 0 && soc <= cfg_.mission.until_soc) return false;
      cursor_ = ProfileCursor(cfg_.profile);
      local_step_ = 0;
    } else {
      local_step_ = j;
    }
    const double t = static_cast<double>(local_step_) * cfg_.dt_s;
    driving_ = local_step_ < drive_steps_;
    start_ = driving_ ? cursor_.at(t) : Command{};
    mid_ = driving_ ? cursor_.at(t + 0.5 * cfg_.dt_s) : Command{};
    return true;
  }
  const Command& start() const { return start_; }  // the command at the step's start
  const Command& mid() const { return mid_; }      // ... at its middle
  bool driving() const { return driving_; }
  // The step just taken ends the mission's drive (it is delivered) or its dwell.
  bool driveEnds() const { return local_step_ + 1 == drive_steps_; }
  bool periodEnds() const { return local_step_ + 1 == period_steps_; }
  int mission() const { return static_cast<int>(mission_); }  // 0-based, the one under way

 private:
  const RunConfig& cfg_;
  ProfileCursor cursor_;
  long drive_steps_, period_steps_, max_steps_;
  long mission_ = 0, local_step_ = 0;
  bool driving_ = true;
  Command start_, mid_;
};

}  // namespace amr
