#include "results/traction_check.h"

#include <algorithm>
#include <cmath>

namespace amr {
namespace {

// f/grip, 0 for no demand (at rest on a frictionless floor), huge for a demand on none.
double share(double f, double grip) { return f == 0 ? 0 : grip > 0 ? f / grip : 1e300; }

double longitudinalFriction(const AnalyticParams& p) {
  return p.mu_s * (p.contact_law == ContactLaw::Ellipse ? p.longitudinal_friction_ratio : 1.0);
}

}  // namespace

TractionLimits tractionLimits(const AnalyticParams& p) {
  const double normal_m_s2 = p.g_m_s2 * std::cos(p.grade_rad);
  const double mu_long = longitudinalFriction(p);
  return {std::max(0.0, mu_long * normal_m_s2 - p.g_m_s2 * std::sin(p.grade_rad)),
          mu_long * p.m_kg * normal_m_s2 * 0.5 * p.L_m / p.Iz_kgm2};
}

TractionCheck checkTraction(const AnalyticParams& p, const Profile& profile, const Pose2& start,
                            double dt_s) {
  const double normal_m_s2 = p.g_m_s2 * std::cos(p.grade_rad),
               pull_m_s2 = p.g_m_s2 * std::sin(p.grade_rad);
  const double grip_long = longitudinalFriction(p) * normal_m_s2, grip_lat = p.mu_s * normal_m_s2;
  const double moment_grip = grip_long * p.m_kg * 0.5 * p.L_m;  // [N·m]
  TractionCheck c;
  double heading0 = start.theta_rad;
  for (const ProfilePiece& piece : profile.pieces()) {
    const int n = std::max(1, static_cast<int>(std::ceil(piece.duration_s / dt_s)));
    for (int i = 0; i < n; ++i) {
      const double tau = (i + 0.5) * piece.duration_s / n;  // within the piece
      const double v = piece.v0_m_s + piece.a_m_s2 * tau,
                   w = piece.w0_rad_s + piece.alpha_rad_s2 * tau;
      // The uphill direction in the body frame: friction holds the robot against the pull.
      const double heading = heading0 + piece.w0_rad_s * tau + 0.5 * piece.alpha_rad_s2 * tau * tau,
                   up = p.grade_heading_rad - heading;
      const double fx = piece.a_m_s2 + pull_m_s2 * std::cos(up),
                   fy = v * w + pull_m_s2 * std::sin(up);
      const double demand = std::hypot(share(fx, grip_long), share(fy, grip_lat)) +
                            share(p.Iz_kgm2 * std::abs(piece.alpha_rad_s2), moment_grip);
      const double t = piece.t0_s + tau;
      if (demand > c.peak_demand) c.peak_demand = demand, c.peak_t_s = t;
      if (demand > 1 && !c.exceeded()) {
        c.first_excess_t_s = t;
        c.first_excess = {v, w, piece.a_m_s2, piece.alpha_rad_s2};
      }
    }
    heading0 += piece.w0_rad_s * piece.duration_s +
                0.5 * piece.alpha_rad_s2 * piece.duration_s * piece.duration_s;
  }
  return c;
}

}  // namespace amr
