// Settings of the contact-physics backend, with the reason for each default (see the facts about
// Debian's Bullet 3.24 in the README).
#pragma once

#include "analytic/contact_law.h"

namespace amr {

struct PhysicsSettings {
  ContactLaw contact_law = ContactLaw::Circle;  // Coulomb's law: see analytic/contact_law.h
  // Ellipse only: μ_longitudinal / μ_lateral [-], μ_lateral being the combined wheel × floor
  // friction. A ratio, so that it stays a tyre property when the floor's friction changes.
  double longitudinal_friction_ratio = 1.0;
  // Soft wheel contacts. Rigid four-wheel contact is statically indeterminate: the solver settled
  // on a diagonal load split (~12/33/33/12 N) and the wheel speed loops fought. A tyre-like
  // stiffness spreads the load evenly; static deflection m·g/(4k) = 0.2 mm here.
  double contact_stiffness_N_per_m = 1e5;
  double contact_damping_N_s_per_m = 1e3;  // ζ ≈ c/(2√(k·m/4)) ≈ 1.1: no bouncing
  int solver_iterations =
      20;  // measured: 10, 20 and 40 give the in-place torque to 1e-5 N·m; 5 is 3e-4 N·m off
  // The solver stops early when an iteration changed no contact row's velocity by more than
  // √(this) [m²/s²] (Bullet's leastSquaresResidualThreshold); its rows start from the previous
  // step's impulses. 1e-10 (10 µm/s): 5.2 iterations a step on the bench, the four experiments
  // within 0.033 % charge and 3.2 mm final pose of the converged reference
  // (tools/check_physics_accuracy.sh), the same to those digits as 1e-12 (6.4 iterations).
  double solver_residual_m2_s2 = 1e-10;
  double settle_s = 0.3;  // at rest before the profile starts: contacts reach equilibrium
};

// The ellipse contact law with μ_longitudinal/μ_lateral = ratio.
inline void useEllipse(PhysicsSettings& p, double ratio) {
  p.contact_law = ContactLaw::Ellipse;
  p.longitudinal_friction_ratio = ratio;
}

}  // namespace amr
