// Optional pose tracking (Kanayama et al., 1990): corrects the commanded v, ω from the pose error
// expressed in the robot frame, so a robot that slips still follows the route.
//   e_x = cosθ·Δx + sinθ·Δy,  e_y = −sinθ·Δx + cosθ·Δy,  e_θ = θ_ref − θ
//   v = v_ref·cos e_θ + k_x·e_x,   ω = ω_ref + v_ref·(k_y·e_y + k_θ·sin e_θ)
// The feed-forward accelerations stay the reference's. Errors inside a deadband are ignored: a
// skid-steer robot needs the whole sliding moment μ·m·g·a before it yaws at all, so correcting a
// millimetre scrubs the tyres back and forth for nothing.
#pragma once

#include <cmath>

#include "analytic/kinematics.h"
#include "common/angles.h"
#include "trajectory/profile.h"

namespace amr {

struct PoseTrackingGains {
  double k_x_per_s = 3.0;      // along-track error → speed
  double k_y_per_m2 = 40.0;    // cross-track error → yaw rate (scaled by v_ref)
  double k_theta_per_m = 8.0;  // heading error → yaw rate (scaled by v_ref)
  double deadband_m = 0.005;   // cross- and along-track errors below this are ignored
  double deadband_rad = 0.01;  // heading errors below this are ignored
};

inline double deadband(double e, double width) {
  return e > width ? e - width : (e < -width ? e + width : 0.0);
}

inline Command trackPose(const Command& ref, const Pose2& ref_pose, const Pose2& pose,
                         const PoseTrackingGains& k) {
  const double dx = ref_pose.x_m - pose.x_m, dy = ref_pose.y_m - pose.y_m;
  const double c = std::cos(pose.theta_rad), s = std::sin(pose.theta_rad);
  const double ex = deadband(c * dx + s * dy, k.deadband_m),
               ey = deadband(-s * dx + c * dy, k.deadband_m);
  const double eth =
      deadband(std::remainder(ref_pose.theta_rad - pose.theta_rad, 2 * kPi), k.deadband_rad);
  Command out = ref;
  out.v_m_s = ref.v_m_s * std::cos(eth) + k.k_x_per_s * ex;
  out.w_rad_s = ref.w_rad_s + ref.v_m_s * (k.k_y_per_m2 * ey + k.k_theta_per_m * std::sin(eth));
  return out;
}

}  // namespace amr
