// The slip law with a rate: a wheel's friction grows with its slip speed over a characteristic
// slip velocity v_s [m/s] (scenario key floor.slip_velocity_m_s) and saturates at the Coulomb
// bound of contact_law.h's circle or ellipse. One definition for both models: the analytic
// model's per-wheel solution (analytic/skid_solution.cpp) and the physics backend's friction
// block (physics/friction_law.h). Derivation and measurements: docs/contact_law.md.
//
// The force per unit load is the negative gradient of the convex potential
//   ψ(s) = √(μ_long²·s_x² + μ_lat²·s_y² + μ_lat²·v²),   f = −∇ψ,
// so on the circle (μ_long = μ_lat = μ) |f| = μ·g(|s|/v), g(σ) = σ/√(1 + σ²), along −s/|s|:
// a viscous creep μ/v per slip speed below v, Coulomb's μ above it. Why this g (and not tanh or
// 1 − e^−σ): it is the gradient of an algebraic convex potential, so the analytic model's balances
// stay the optimality conditions of a convex problem (the minimum of Σ N_i·ψ(s_i)), the physics
// block stays a convex 2D minimisation with a unique answer, it costs one square root, and it is
// the form the analytic model already used as its numerical regularisation (v the solver's ε):
// the numerical ε is this law's v → 0 limit, added in quadrature (v² = v_s² + ε²).
#pragma once

#include <cmath>

namespace amr {

// The force per unit load f = −∇ψ at slip s and its derivative ∂f/∂s = −∇²ψ (symmetric:
// df[0] = ∂f_x/∂s_x, df[1] = ∂f_x/∂s_y = ∂f_y/∂s_x, df[2] = ∂f_y/∂s_y); psi = ψ(s).
// scale2 = μ_lat²·v² [m²/s²]; > 0 unless every slip is known to be non-zero.
struct SlipLawForce {
  double fx, fy;
  double df[3];
  double psi;
};

inline SlipLawForce slipLawForce(double sx, double sy, double mu_long2, double mu_lat2,
                                 double scale2) {
  const double g0 = mu_long2 * sx, g1 = mu_lat2 * sy;
  const double n2 = mu_long2 * sx * sx + mu_lat2 * sy * sy + scale2, n = std::sqrt(n2), n3 = n2 * n;
  return {-g0 / n,
          -g1 / n,
          {-(mu_long2 / n - g0 * g0 / n3), g0 * g1 / n3, -(mu_lat2 / n - g1 * g1 / n3)},
          n};
}

// g(σ) on the circle: the share of μN a slip speed |s| draws, |s|/√(|s|² + v²) (v = 0: 1).
inline double slipLawShare(double slip_m_s, double v_m_s) {
  return v_m_s > 0 ? slip_m_s / std::hypot(slip_m_s, v_m_s) : 1.0;
}

}  // namespace amr
