#include "physics/wheel_aligned_solver.h"

#include <BulletCollision/NarrowPhaseCollision/btPersistentManifold.h>
#include <BulletDynamics/Featherstone/btMultiBodyLinkCollider.h>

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
    } else if (btMultiBodyLinkCollider::upcast(m->getBody0()) || btMultiBodyLinkCollider::upcast(m->getBody1())) {
      convertMultiBodyContact(m, info);  // chassis contacts: Bullet's own treatment
    } else {
      convertContact(m, info);
    }
  }
  // The multibody constraints (none in amrtwin's worlds, but keep Bullet's behaviour).
  btMultiBodyConstraintSolver::convertContacts(manifolds, 0, info);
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
    setupMultiBodyContactConstraint(c, cp.m_normalWorldOnB, cp.m_appliedImpulse, cp, info, relaxation, false);
    // Friction rows: across the wheel (the axle projected on the contact plane) and along it.
    const btVector3& n = cp.m_normalWorldOnB;
    btVector3 across = axle - n * axle.dot(n);
    if (across.length2() < 1e-12) btPlaneSpace1(n, cp.m_lateralFrictionDir1, across);  // wheel on its side
    across.normalize();
    cp.m_lateralFrictionDir1 = across.cross(n).normalized();  // rolling direction
    cp.m_lateralFrictionDir2 = across;
    // Rolling friction about the axle. With pyramid friction Bullet files it among the friction
    // rows, so the two sliding rows come after it and the normal row points at them.
    RowRef torsional;
    if (cp.m_combinedRollingFriction > 0) {
      const bool cone = (info.m_solverMode & SOLVER_USE_2_FRICTION_DIRECTIONS) &&
                        !(info.m_solverMode & SOLVER_DISABLE_IMPLICIT_CONE_FRICTION);
      torsional = {cone ? &m_multiBodyTorsionalFrictionContactConstraints : &m_multiBodyFrictionContactConstraints, 0};
      torsional.row = torsional.array->size();
      addMultiBodyTorsionalFrictionConstraint(across, m, normal_row, cp, cp.m_combinedRollingFriction,
                                              col0, col1, relaxation, info);
    }
    if (cp.m_combinedSpinningFriction > 0)
      addMultiBodySpinningFrictionConstraint(n, m, normal_row, cp, cp.m_combinedSpinningFriction, col0,
                                             col1, relaxation, info);
    const int friction_row = m_multiBodyFrictionContactConstraints.size();
    c.m_frictionIndex = friction_row;
    addMultiBodyFrictionConstraint(cp.m_lateralFrictionDir1, cp.m_appliedImpulseLateral1, m, normal_row,
                                   cp, col0, col1, relaxation, info);
    addMultiBodyFrictionConstraint(cp.m_lateralFrictionDir2, cp.m_appliedImpulseLateral2, m, normal_row,
                                   cp, col0, col1, relaxation, info);

    WheelContactRecord r;
    r.wheel = wheel;
    r.lever_arm = (wheel_is_a ? cp.getPositionWorldOnA() : cp.getPositionWorldOnB()) -
                  wheel_col->getWorldTransform().getOrigin();
    r.normal_on_wheel = wheel_is_a ? n : -n;
    r.dir_rolling = cp.m_lateralFrictionDir1;
    r.dir_axle = across;
    records_.push_back(r);
    pending_.push_back({records_.size() - 1, normal_row, friction_row, torsional, wheel_is_a});
  }
}

btScalar WheelAlignedSolver::solveGroupCacheFriendlyFinish(btCollisionObject** bodies, int count,
                                                           const btContactSolverInfo& info) {
  // Impulses act on body A with the row's sign and on B with the opposite one.
  for (const Pending& p : pending_) {
    WheelContactRecord& r = records_[p.record];
    const double s = p.wheel_is_a ? 1.0 : -1.0;
    r.normal_impulse_N_s = m_multiBodyNormalContactConstraints[p.normal_row].m_appliedImpulse;
    r.rolling_impulse_N_s = s * m_multiBodyFrictionContactConstraints[p.friction_row].m_appliedImpulse;
    r.lateral_impulse_N_s = s * m_multiBodyFrictionContactConstraints[p.friction_row + 1].m_appliedImpulse;
    if (p.torsional.array)
      r.rolling_friction_impulse_Nm_s = s * (*p.torsional.array)[p.torsional.row].m_appliedImpulse;
  }
  pending_.clear();
  return btMultiBodyConstraintSolver::solveGroupCacheFriendlyFinish(bodies, count, info);
}

}  // namespace amr
