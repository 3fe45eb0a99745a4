#include "report/log_playback.h"

namespace amr {
namespace {
// A row logged at t counts as at t: the log's times are sums of steps, off by rounding.
constexpr double kSameInstant_s = 1e-9;
}  // namespace

const LogRow* LogPlayback::rowAt(double t) {
  for (; next_ < log_.size() && log_[next_].t_s <= t + kSameInstant_s; ++next_) {
    const LogRow& row = log_[next_];
    for (int k = 0; k < kWheels; ++k)
      wheel_angle_rad_[k] += row.wheel_speed_rad_s[k] * (row.t_s - passed_t_s_);
    passed_t_s_ = row.t_s;
  }
  if (log_.empty()) return nullptr;
  return next_ ? &log_[next_ - 1] : &log_.front();
}

RobotPose LogPlayback::poseAt(double t) {
  RobotPose p;
  const LogRow* row = rowAt(t);
  if (!row) return p;
  p.x_m = row->pose.x_m;
  p.y_m = row->pose.y_m;
  p.yaw_rad = row->pose.theta_rad;
  p.wheel_angle_rad = wheel_angle_rad_;
  return p;
}

}  // namespace amr
