#include "physics/wheel_aligned_solver.h"

#include <BulletCollision/NarrowPhaseCollision/btPersistentManifold.h>
#include <BulletDynamics/Featherstone/btMultiBodyLinkCollider.h>

#include "physics/friction_law.h"

namespace amr {

int WheelAlignedSolver::wheelOf(const btCollisionObject* o) const {
  for (size_t k = 0; k < wheels_.size(); ++k)
    if (wheels_[k] == o) return static_cast<int>(k);
  return -1;
}

void WheelAlignedSolver::convertContacts(btPersistentManifold** manifolds, int count,
                                         const btContactSolverInfo& info) {
  pending_.clear();
  for (int i = 0; i < count; ++i) {
    btPersistentManifold* m = manifolds[i];
    const int wa = wheelOf(m->getBody0()), wb = wheelOf(m->getBody1());
    if (wa >= 0 || wb >= 0) {
      convertWheelContact(m, wa >= 0 ? wa : wb, wa >= 0, info);
    } else if (btMultiBodyLinkCollider::upcast(m->getBody0()) ||
               btMultiBodyLinkCollider::upcast(m->getBody1())) {
      convertMultiBodyContact(m, info);  // chassis contacts: Bullet's own treatment
    } else {
      convertContact(m, info);
    }
  }
  // The multibody constraints (none in amrtwin's worlds, but keep Bullet's behaviour).
  btMultiBodyConstraintSolver::convertContacts(manifolds, 0, info);
  is_wheel_row_.assign(m_multiBodyFrictionContactConstraints.size(), 0);
  for (const Pending& p : pending_)
    is_wheel_row_[p.friction_row] = is_wheel_row_[p.friction_row + 1] = 1;
}

// One wheel manifold: a normal row, two friction rows along the wheel and across it, and rolling
// friction about the axle, following the structure of Bullet's convertMultiBodyContact.
void WheelAlignedSolver::convertWheelContact(btPersistentManifold* m, int wheel, bool wheel_is_a,
                                             const btContactSolverInfo& info) {
  auto* col0 = const_cast<btCollisionObject*>(m->getBody0());
  auto* col1 = const_cast<btCollisionObject*>(m->getBody1());
  const btMultiBodyLinkCollider* fa = btMultiBodyLinkCollider::upcast(col0);
  const btMultiBodyLinkCollider* fb = btMultiBodyLinkCollider::upcast(col1);
  btMultiBody* mba = fa ? fa->m_multiBody : nullptr;
  btMultiBody* mbb = fb ? fb->m_multiBody : nullptr;
  const int body_a = mba ? -1 : getOrInitSolverBody(*col0, info.m_timeStep);
  const int body_b = mbb ? -1 : getOrInitSolverBody(*col1, info.m_timeStep);
  const btMultiBodyLinkCollider* wheel_col = wheels_[wheel];
  const btVector3 axle = wheel_col->getWorldTransform().getBasis().getColumn(1);  // link +y

  for (int j = 0; j < m->getNumContacts(); ++j) {
    btManifoldPoint& cp = m->getContactPoint(j);
    if (cp.getDistance() > m->getContactProcessingThreshold()) {
      cp.m_appliedImpulse = 0;
      cp.m_prevRHS = 0;
      continue;
    }
    btScalar relaxation;
    const int normal_row = m_multiBodyNormalContactConstraints.size();
    btMultiBodySolverConstraint& c = m_multiBodyNormalContactConstraints.expandNonInitializing();
    c.m_orgConstraint = nullptr;
    c.m_orgDofIndex = -1;
    c.m_solverBodyIdA = body_a;
    c.m_solverBodyIdB = body_b;
    c.m_multiBodyA = mba;
    c.m_linkA = fa ? fa->m_link : -1;
    c.m_multiBodyB = mbb;
    c.m_linkB = fb ? fb->m_link : -1;
    c.m_originalContactPoint = &cp;
    setupMultiBodyContactConstraint(c, cp.m_normalWorldOnB, cp.m_appliedImpulse, cp, info,
                                    relaxation, false);
    // Friction rows: across the wheel (the axle projected on the contact plane) and along it.
    const btVector3& n = cp.m_normalWorldOnB;
    btVector3 across = axle - n * axle.dot(n);
    if (across.length2() < 1e-12)
      btPlaneSpace1(n, cp.m_lateralFrictionDir1, across);  // wheel on its side
    across.normalize();
    cp.m_lateralFrictionDir1 = across.cross(n).normalized();  // rolling direction
    cp.m_lateralFrictionDir2 = across;
    // Rolling friction about the axle. In pyramid mode (set by BulletRobot) Bullet files it among
    // the friction rows, so the two sliding rows come after it and the normal row points at them.
    int torsional_row = -1;
    if (cp.m_combinedRollingFriction > 0) {
      torsional_row = m_multiBodyFrictionContactConstraints.size();
      addMultiBodyTorsionalFrictionConstraint(
          across, m, normal_row, cp, cp.m_combinedRollingFriction, col0, col1, relaxation, info);
    }
    if (cp.m_combinedSpinningFriction > 0)
      addMultiBodySpinningFrictionConstraint(n, m, normal_row, cp, cp.m_combinedSpinningFriction,
                                             col0, col1, relaxation, info);
    const int friction_row = m_multiBodyFrictionContactConstraints.size();
    m_multiBodyNormalContactConstraints[normal_row].m_frictionIndex = friction_row;
    addMultiBodyFrictionConstraint(cp.m_lateralFrictionDir1, cp.m_appliedImpulseLateral1, m,
                                   normal_row, cp, col0, col1, relaxation, info);
    addMultiBodyFrictionConstraint(cp.m_lateralFrictionDir2, cp.m_appliedImpulseLateral2, m,
                                   normal_row, cp, col0, col1, relaxation, info);

    WheelContactRecord r;
    r.wheel = wheel;
    r.lever_arm = (wheel_is_a ? cp.getPositionWorldOnA() : cp.getPositionWorldOnB()) -
                  wheel_col->getWorldTransform().getOrigin();
    r.normal_on_wheel = wheel_is_a ? n : -n;
    r.dir_rolling = cp.m_lateralFrictionDir1;
    r.dir_axle = across;
    records_.push_back(r);

    Pending p{records_.size() - 1, normal_row, friction_row, torsional_row, wheel_is_a, {}, {}};
    const btMultiBodySolverConstraint* rows[2] = {
        &m_multiBodyFrictionContactConstraints[friction_row],
        &m_multiBodyFrictionContactConstraints[friction_row + 1]};
    for (int a = 0; a < 2; ++a) {
      for (int b = 0; b < 2; ++b) p.W(a, b) = coupling(*rows[a], *rows[b]);
      // Bullet's friction row wants the impulse rhs = −v_free·jacDiagABInv (friction CFM is 0).
      p.free_slip[a] = -rows[a]->m_rhs / rows[a]->m_jacDiagABInv;
    }
    p.W = 0.5 * (p.W + p.W.transpose());  // symmetric up to rounding
    pending_.push_back(p);
  }
}

// Σ J·x over both sides of row i, x read from index xa for side A and xb for side B; a static side
// (the floor) moves not.
double WheelAlignedSolver::jacobianDot(const btMultiBodySolverConstraint& i,
                                       const btAlignedObjectArray<btScalar>& x, int xa,
                                       int xb) const {
  double s = 0;
  if (i.m_multiBodyA)
    for (int k = 0; k < i.m_multiBodyA->getNumDofs() + 6; ++k)
      s += m_data.m_jacobians[i.m_jacAindex + k] * x[xa + k];
  if (i.m_multiBodyB)
    for (int k = 0; k < i.m_multiBodyB->getNumDofs() + 6; ++k)
      s += m_data.m_jacobians[i.m_jacBindex + k] * x[xb + k];
  return s;
}

double WheelAlignedSolver::velocityChange(const btMultiBodySolverConstraint& i) const {
  return jacobianDot(i, m_data.m_deltaVelocities, i.m_deltaVelAindex, i.m_deltaVelBindex);
}

double WheelAlignedSolver::coupling(const btMultiBodySolverConstraint& i,
                                    const btMultiBodySolverConstraint& j) const {
  return jacobianDot(i, m_data.m_deltaVelocitiesUnitImpulse, j.m_jacAindex, j.m_jacBindex);
}

// As Bullet's row solver does: the solver's velocity deltas, and the multibody's velocities
// directly (Bullet 3.24 builds with DIRECTLY_UPDATE_VELOCITY_DURING_SOLVER_ITERATIONS).
void WheelAlignedSolver::applyImpulse(const btMultiBodySolverConstraint& row, double impulse) {
  if (row.m_multiBodyA) {
    btScalar* dv = &m_data.m_deltaVelocitiesUnitImpulse[row.m_jacAindex];
    applyDeltaVee(dv, impulse, row.m_deltaVelAindex, row.m_multiBodyA->getNumDofs() + 6);
    row.m_multiBodyA->applyDeltaVeeMultiDof2(dv, impulse);
  }
  if (row.m_multiBodyB) {
    btScalar* dv = &m_data.m_deltaVelocitiesUnitImpulse[row.m_jacBindex];
    applyDeltaVee(dv, impulse, row.m_deltaVelBindex, row.m_multiBodyB->getNumDofs() + 6);
    row.m_multiBodyB->applyDeltaVeeMultiDof2(dv, impulse);
  }
}

btScalar WheelAlignedSolver::solveWheelFriction(Pending& p) {
  btMultiBodySolverConstraint& along = m_multiBodyFrictionContactConstraints[p.friction_row];
  btMultiBodySolverConstraint& across = m_multiBodyFrictionContactConstraints[p.friction_row + 1];
  const Eigen::Vector2d lambda(along.m_appliedImpulse, across.m_appliedImpulse);
  const Eigen::Vector2d slip =
      p.free_slip + Eigen::Vector2d(velocityChange(along), velocityChange(across));
  const double mu = along.m_friction;  // the combined wheel × floor friction
  const double mu_long = law_ == ContactLaw::Ellipse ? longitudinal_ratio_ * mu : mu;
  const Eigen::Vector2d next = frictionImpulse(
      law_, lambda, slip, p.W, m_multiBodyNormalContactConstraints[p.normal_row].m_appliedImpulse,
      mu_long, mu);
  const Eigen::Vector2d delta = next - lambda;
  applyImpulse(along, delta[0]);
  applyImpulse(across, delta[1]);
  along.m_appliedImpulse = next[0];
  across.m_appliedImpulse = next[1];
  // Bullet's residual: the velocity change the update made, per row.
  return std::max(std::abs(delta[0] * p.W(0, 0)), std::abs(delta[1] * p.W(1, 1)));
}

btScalar WheelAlignedSolver::solveSingleIteration(int iteration, btCollisionObject** bodies,
                                                  int numBodies, btPersistentManifold** manifolds,
                                                  int numManifolds, btTypedConstraint** constraints,
                                                  int numConstraints,
                                                  const btContactSolverInfo& info,
                                                  btIDebugDraw* debugDrawer) {
  // Rigid bodies and typed constraints (none in amrtwin's worlds), as Bullet does.
  btScalar r2 = btSequentialImpulseConstraintSolver::solveSingleIteration(
      iteration, bodies, numBodies, manifolds, numManifolds, constraints, numConstraints, info,
      debugDrawer);
  auto row = [this, &r2](btMultiBodySolverConstraint& c) {
    const btScalar r = resolveSingleConstraintRowGeneric(c);
    r2 = btMax(r2, r * r);
  };
  for (int inner = 0; inner < info.m_numNonContactInnerIterations; ++inner)
    for (int i = 0; i < m_multiBodyNonContactConstraints.size(); ++i)
      row(m_multiBodyNonContactConstraints[i]);
  if (iteration >= info.m_numIterations) return r2;
  for (int i = 0; i < m_multiBodyNormalContactConstraints.size(); ++i)
    row(m_multiBodyNormalContactConstraints[i]);
  // Bullet's friction rows other than the wheels' sliding pairs: rolling friction, chassis
  // contacts.
  for (int i = 0; i < m_multiBodyFrictionContactConstraints.size(); ++i) {
    if (is_wheel_row_[i]) continue;
    btMultiBodySolverConstraint& c = m_multiBodyFrictionContactConstraints[i];
    const btScalar normal = m_multiBodyNormalContactConstraints[c.m_frictionIndex].m_appliedImpulse;
    if (normal <= 0) continue;
    c.m_lowerLimit = -c.m_friction * normal;
    c.m_upperLimit = c.m_friction * normal;
    row(c);
  }
  for (Pending& p : pending_) {
    const btScalar r = solveWheelFriction(p);
    r2 = btMax(r2, r * r);
  }
  return r2;
}

btScalar WheelAlignedSolver::solveGroupCacheFriendlyFinish(btCollisionObject** bodies, int count,
                                                           const btContactSolverInfo& info) {
  // Impulses act on body A with the row's sign and on B with the opposite one.
  for (const Pending& p : pending_) {
    WheelContactRecord& r = records_[p.record];
    const double s = p.wheel_is_a ? 1.0 : -1.0;
    r.normal_impulse_N_s = m_multiBodyNormalContactConstraints[p.normal_row].m_appliedImpulse;
    r.rolling_impulse_N_s =
        s * m_multiBodyFrictionContactConstraints[p.friction_row].m_appliedImpulse;
    r.lateral_impulse_N_s =
        s * m_multiBodyFrictionContactConstraints[p.friction_row + 1].m_appliedImpulse;
    if (p.torsional_row >= 0)
      r.rolling_friction_impulse_Nm_s =
          s * m_multiBodyFrictionContactConstraints[p.torsional_row].m_appliedImpulse;
  }
  pending_.clear();
  return btMultiBodyConstraintSolver::solveGroupCacheFriendlyFinish(bodies, count, info);
}

}  // namespace amr
