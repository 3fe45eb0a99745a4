// A backend's log read forward in time, as the pictures need it: the row in force at a time and
// the robot's pose there, its wheel angles integrated from the logged wheel speeds.
#pragma once

#include "render/scene.h"
#include "results/run_result.h"

namespace amr {

class LogPlayback {
 public:
  explicit LogPlayback(const BackendResult& r) : log_(r.log) {}
  // The last row at or before t (the first row before the log starts; null for an empty log).
  // Times asked must not decrease from one call to the next.
  const LogRow* rowAt(double t);
  // The pose of rowAt(t), with the wheel angles turned up to that row (zero before it starts).
  RobotPose poseAt(double t);

 private:
  const std::vector<LogRow>& log_;
  size_t next_ = 0;  // the first row not yet passed
  double passed_t_s_ = 0;
  std::array<double, kWheels> wheel_angle_rad_{};
};

}  // namespace amr
