// Unicycle kinematics of a differential-traction robot, eqs (1)-(5).
// Pose in the world frame W: x, y [m], θ [rad] from +x. v [m/s] along the base +x, ω [rad/s] about +z.
#pragma once

#include <cmath>

namespace amr {

struct Pose2 {
  double x_m = 0, y_m = 0, theta_rad = 0;
};

struct SideSpeeds {
  double left_rad_s = 0, right_rad_s = 0;  // wheel spin speeds; + drives forward
};

// Inverse of (4)-(5) with v_l = R·ω_l, v_r = R·ω_r:  ω_r = (v + ω·L/2)/R,  ω_l = (v − ω·L/2)/R.
inline SideSpeeds wheelSpeedsFor(double v, double w, double R, double L) {
  return {(v - 0.5 * w * L) / R, (v + 0.5 * w * L) / R};
}

// (4) v = (v_r + v_l)/2 and (5) ω = (v_r − v_l)/L.
inline void bodySpeedsFrom(const SideSpeeds& s, double R, double L, double& v, double& w) {
  v = 0.5 * R * (s.right_rad_s + s.left_rad_s);
  w = R * (s.right_rad_s - s.left_rad_s) / L;
}

// (1)-(3) over one step with v, ω taken at the step's midpoint (second order).
inline void integratePose(Pose2& p, double v_mid, double w_mid, double dt) {
  const double theta_mid = p.theta_rad + 0.5 * w_mid * dt;
  p.x_m += v_mid * std::cos(theta_mid) * dt;  // (1)
  p.y_m += v_mid * std::sin(theta_mid) * dt;  // (2)
  p.theta_rad += w_mid * dt;                  // (3)
}

}  // namespace amr
