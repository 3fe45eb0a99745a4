// The friction law of one wheel contact (analytic/contact_law.h), as the solver applies it once
// per iteration: the 2D friction impulse λ = (λ_long, λ_lat) [N·s] along the wheel's rolling
// direction and its axle. Circle: |λ| <= μ·λn, and while sliding λ opposes the slip velocity.
// Ellipse: (λ_long/μ_long)² + (λ_lat/μ_lat)² <= λn², the force normal to the ellipse against the
// slip (maximum dissipation). Pyramid: each row clamped to ±μ·λn on its own, one after the other
// (what Bullet's rows do); the force then need not oppose the slip.
//
// Why the projection uses the block W and not a radial clip (Bullet's implicit cone does the
// latter): solving each row alone and clipping the pair radially reaches a fixed point where the
// force opposes D·c, the slip c scaled row by row by each row's effective mass D = 1/W_ii, not c.
// Along the wheel the effective mass is small (the wheel spins freely, J/R²), across it large (the
// chassis), so the contact tolerates the wrong slip. Measured in place with aligned rows, the
// wheels held at the circle's rim speed 0.423 m/s: the radial clip yawed at 0.555 rad/s, this
// projection at the 2.000 rad/s Coulomb's law gives, at the same torque (the steady force points
// at the centre either way; only the slip under it differs). Minimising ½(λ−λ*)ᵀW(λ−λ*) over the
// disk gives W(λ−λ*) = −κλ, κ >= 0: the slip after the impulse is −κλ, i.e. the force opposes the
// slip, which is Coulomb's law (maximum dissipation).
//
// With a slip velocity v_s > 0 (analytic/slip_law.h, circle and ellipse) the impulse is the law's
// at the slip it leaves: λ = −λn·∇ψ(c) with c = W(λ − λ*), implicit in the slip as a backward
// Euler step (below v_s the law is a damper μN/v_s, which an explicit step at 1 ms would make
// unstable on a wheel's small effective mass J/R²; implicitly it is stable at any step). Then c
// minimises the convex E(c) = ½cᵀW⁻¹c + λ*ᵀc + λn·ψ(c) (its gradient is the law's balance), found
// by Newton's method with a line search on E, from the slip the impulse so far leaves. As v_s → 0,
// λn·ψ tends to the support function of the disk and the minimiser to the projection above.
#pragma once

#include <Eigen/Core>
#include <Eigen/LU>
#include <algorithm>
#include <cmath>

#include "analytic/contact_law.h"
#include "analytic/slip_law.h"

namespace amr {

// The slip law's Newton, from the slip of the previous iteration: the slip is found to 1e-12 m/s,
// ten decades below a turn's slips; 30 steps bound a solve that does not get there.
constexpr int kSlipLawNewtonSteps = 30;
constexpr double kSlipLawSlipTolerance_m_s = 1e-12;

// lambda: the impulse so far; slip: the slip velocity it leaves [m/s]; W: slip velocity change per
// unit impulse [1/kg], symmetric positive definite; normal: λn [N·s]; mu_long, mu_lat [-];
// slip_velocity_m_s: the slip law's v_s (0: Coulomb's law).
inline Eigen::Vector2d slipLawImpulse(const Eigen::Vector2d& lambda, const Eigen::Vector2d& slip,
                                      const Eigen::Matrix2d& W, double normal, double mu_long,
                                      double mu_lat, double slip_velocity_m_s) {
  const Eigen::Matrix2d W_inv = W.inverse();
  const Eigen::Vector2d lambda_free = lambda - W_inv * slip;
  const double ml2 = mu_long * mu_long, mt2 = mu_lat * mu_lat;
  const double scale2 = mt2 * slip_velocity_m_s * slip_velocity_m_s;
  auto energy = [&](const Eigen::Vector2d& c, SlipLawForce& f) {
    f = slipLawForce(c[0], c[1], ml2, mt2, scale2);
    return 0.5 * c.dot(W_inv * c) + lambda_free.dot(c) + normal * f.psi;
  };
  Eigen::Vector2d c = slip;
  SlipLawForce f{}, ft{};
  double e = energy(c, f);
  for (int it = 0; it < kSlipLawNewtonSteps; ++it) {
    const Eigen::Vector2d grad = W_inv * c + lambda_free - normal * Eigen::Vector2d(f.fx, f.fy);
    Eigen::Matrix2d H = W_inv;
    H(0, 0) -= normal * f.df[0];
    H(0, 1) -= normal * f.df[1];
    H(1, 0) -= normal * f.df[1];
    H(1, 1) -= normal * f.df[2];
    const Eigen::Vector2d step = -H.inverse() * grad;
    if (step.norm() <= kSlipLawSlipTolerance_m_s) break;
    double t = 1;  // halve the step until the energy falls
    for (; t > 1e-6; t *= 0.5) {
      const Eigen::Vector2d ct = c + t * step;
      const double et = energy(ct, ft);
      if (et <= e) {
        c = ct;
        e = et;
        f = ft;
        break;
      }
    }
    if (t <= 1e-6) break;  // at the minimum to rounding
  }
  return lambda_free + W_inv * c;
}

inline Eigen::Vector2d frictionImpulse(ContactLaw law, const Eigen::Vector2d& lambda,
                                       const Eigen::Vector2d& slip, const Eigen::Matrix2d& W,
                                       double normal, double mu_long, double mu_lat,
                                       double slip_velocity_m_s = 0) {
  if (normal <= 0) return Eigen::Vector2d::Zero();  // no load, no friction
  if (slip_velocity_m_s > 0 && law != ContactLaw::Pyramid)
    return slipLawImpulse(lambda, slip, W, normal, mu_long, mu_lat, slip_velocity_m_s);
  if (law == ContactLaw::Pyramid) {
    Eigen::Vector2d l = lambda, c = slip;
    const double bound[2] = {mu_long * normal, mu_lat * normal};
    for (int i = 0; i < 2; ++i) {
      const double next = std::clamp(l[i] - c[i] / W(i, i), -bound[i], bound[i]);
      c += W.col(i) * (next - l[i]);
      l[i] = next;
    }
    return l;
  }
  // In scaled coordinates u = S⁻¹λ, S = diag(μ_long, μ_lat)·λn, the bound is the unit disk and
  // the metric W' = S·W·S. Project u* = S⁻¹λ* in W': u(κ) = (W' + κI)⁻¹W'u*, |u(κ)| = 1.
  const Eigen::Vector2d lambda_free = lambda - W.inverse() * slip;
  const Eigen::Vector2d s(mu_long * normal, mu_lat * normal);
  const Eigen::Vector2d u_free = lambda_free.cwiseQuotient(s);
  if (u_free.squaredNorm() <= 1.0) return lambda_free;  // sticking
  const Eigen::Matrix2d Ws = s.asDiagonal() * W * s.asDiagonal();
  const Eigen::Vector2d Wu = Ws * u_free;
  // φ(κ) = 1/|u(κ)| − 1 rises from φ(0) < 0, concave: Newton from κ = 0 approaches the root from
  // below; the bracket [0, |W'u*|] (where |u| <= |W'u*|/κ <= 1) catches any stray step.
  double lo = 0, hi = Wu.norm(), kappa = 0;
  Eigen::Vector2d u = u_free;
  for (int it = 0; it < 50; ++it) {
    const Eigen::Matrix2d A_inv = (Ws + kappa * Eigen::Matrix2d::Identity()).inverse();
    u = A_inv * Wu;
    const double n = u.norm(), phi = 1.0 / n - 1.0;
    if (std::abs(phi) < 1e-14) break;
    (phi < 0 ? lo : hi) = kappa;
    const double dphi = u.dot(A_inv * u) / (n * n * n);
    const double next = kappa - phi / dphi;
    kappa = (next > lo && next < hi) ? next : 0.5 * (lo + hi);
  }
  return s.cwiseProduct(u / u.norm());  // on the boundary exactly
}

}  // namespace amr
