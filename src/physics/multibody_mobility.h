// The mobility M⁻¹ of a btMultiBody (its velocity change per unit generalised impulse), taken
// from Bullet's own articulated-body algorithm and kept for the step, so that a contact row's
// response M⁻¹Jᵀ costs one small matrix product instead of one articulated-body pass a row
// (btMultiBody::calcAccelerationDeltasMultiDof, 39 % of a step with 16 rows, callgrind).
//
// Bullet's generalised velocity is u_W = (ω, v of the base CoM, both in world axes; the joint
// speeds). In the base's axes, u_L = T·u_W with T = diag(R, R, 1) and R the world-to-base
// rotation, the mass matrix is M_L = T·M_W·Tᵀ and M_W⁻¹ = Tᵀ·M_L⁻¹·T.
//
// When every link hangs on the base by a fixed joint, or by a revolute joint whose link has its
// CoM on the axis and an inertia symmetric about it (a round wheel), the kinetic energy in the
// base's axes does not depend on the joint angles nor on the base's pose: M_L is constant, and
// M_L⁻¹ is measured once (one pass of calcAccelerationDeltasMultiDof per degree of freedom, 10
// for the default robot) and rotated every step. Otherwise it is measured again every step.
#pragma once

#include <BulletDynamics/Featherstone/btMultiBody.h>

#include <vector>

namespace amr {

class MultiBodyMobility {
 public:
  // Reads the body's structure (finalised) to decide whether M_L is constant.
  explicit MultiBodyMobility(const btMultiBody& body);

  // For the step: after Bullet's forward dynamics of the step (which caches what
  // calcAccelerationDeltasMultiDof reads), before the step's positions are integrated.
  void update(const btMultiBody& body);
  // out = M_W⁻¹·f for a generalised impulse f in Bullet's layout (6 + dofs entries) [N·s, N·m·s].
  void apply(const btScalar* f, btScalar* out);
  // A row's Jacobian in Bullet's layout (fillConstraintJacobianMultiDof): the rate of
  // n_lin·(velocity of the point p of link) + n_ang·(angular velocity of link), all world axes,
  // for a link hanging on the base; from the link's world transform of the step (Bullet's
  // forward kinematics) instead of a pass over the link's chain, which Bullet makes a row.
  static void jacobian(const btMultiBody& body, int link, const btVector3& p,
                       const btVector3& n_lin, const btVector3& n_ang, btScalar* jac);
  bool constantInBaseAxes() const { return constant_; }

 private:
  int n_;                       // 6 + the body's degrees of freedom
  bool constant_;               // M_L does not depend on the configuration
  bool measured_ = false;       // M_L⁻¹ holds a measurement
  std::vector<double> Minv_L_;  // M_L⁻¹, column-major [1/kg, 1/(kg·m), 1/(kg·m²)]
  btMatrix3x3 R_;               // world to base, this step
  std::vector<double> x_;       // scratch for apply
};

}  // namespace amr
