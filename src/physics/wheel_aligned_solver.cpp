#include "physics/wheel_aligned_solver.h"

#include <BulletCollision/NarrowPhaseCollision/btPersistentManifold.h>
#include <BulletDynamics/Featherstone/btMultiBodyLinkCollider.h>

#include <algorithm>
#include <stdexcept>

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
  mobility_updated_ = false;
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
  // The multibody constraints' rows: a per-side drive's chains (bullet_robot.h).
  btMultiBodyConstraintSolver::convertContacts(manifolds, 0, info);
  is_wheel_row_.assign(m_multiBodyFrictionContactConstraints.size(), 0);
  for (const Pending& p : pending_)
    is_wheel_row_[p.friction_row] = is_wheel_row_[p.friction_row + 1] = 1;
}

void WheelAlignedSolver::setWheels(const std::vector<const btMultiBodyLinkCollider*>& colliders) {
  wheels_ = colliders;
  rolling_warm_start_.assign(colliders.size(), 0.0);
  mobility_.emplace(*colliders.at(0)->m_multiBody);
}

// One wheel manifold: a normal row, two friction rows along the wheel and across it, and rolling
// friction about the axle, following the structure of Bullet's convertMultiBodyContact.
void WheelAlignedSolver::convertWheelContact(btPersistentManifold* m, int wheel, bool wheel_is_a,
                                             const btContactSolverInfo& info) {
  auto* col0 = const_cast<btCollisionObject*>(m->getBody0());
  auto* col1 = const_cast<btCollisionObject*>(m->getBody1());
  const btMultiBodyLinkCollider* wheel_col = wheels_[wheel];
  const btVector3 axle = wheel_col->getWorldTransform().getBasis().getColumn(1);  // link +y

  for (int j = 0; j < m->getNumContacts(); ++j) {
    btManifoldPoint& cp = m->getContactPoint(j);
    if (cp.getDistance() > m->getContactProcessingThreshold()) {
      cp.m_appliedImpulse = 0;
      cp.m_prevRHS = 0;
      continue;
    }
    if (!mobility_updated_) {  // the robot's M⁻¹ for this step, once
      mobility_->update(*wheel_col->m_multiBody);
      mobility_updated_ = true;
    }
    const int normal_row = m_multiBodyNormalContactConstraints.size();
    addWheelRow(m_multiBodyNormalContactConstraints, RowKind::Normal, cp.m_normalWorldOnB, m, -1,
                cp, info);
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
      addWheelRow(m_multiBodyFrictionContactConstraints, RowKind::Rolling, across, m, normal_row,
                  cp, info);
    }
    if (cp.m_combinedSpinningFriction > 0)
      addMultiBodySpinningFrictionConstraint(n, m, normal_row, cp, cp.m_combinedSpinningFriction,
                                             col0, col1, info.m_sor, info);
    const int friction_row = m_multiBodyFrictionContactConstraints.size();
    m_multiBodyNormalContactConstraints[normal_row].m_frictionIndex = friction_row;
    addWheelRow(m_multiBodyFrictionContactConstraints, RowKind::Friction, cp.m_lateralFrictionDir1,
                m, normal_row, cp, info);
    addWheelRow(m_multiBodyFrictionContactConstraints, RowKind::Friction, across, m, normal_row, cp,
                info);

    WheelContactRecord r;
    r.wheel = wheel;
    r.lever_arm = (wheel_is_a ? cp.getPositionWorldOnA() : cp.getPositionWorldOnB()) -
                  wheel_col->getWorldTransform().getOrigin();
    r.normal_on_wheel = wheel_is_a ? n : -n;
    r.dir_rolling = cp.m_lateralFrictionDir1;
    r.dir_axle = across;
    records_.push_back(r);

    Pending p{records_.size() - 1, normal_row, friction_row, torsional_row, wheel_is_a, {}};
    for (int a = 0; a < 2; ++a) {
      const btMultiBodySolverConstraint& row =
          m_multiBodyFrictionContactConstraints[friction_row + a];
      // Bullet's friction row wants the impulse rhs = −v_free·jacDiagABInv (friction CFM is 0).
      p.free_slip[a] = -row.m_rhs / row.m_jacDiagABInv;
    }
    pending_.push_back(p);
  }
}

// Bullet 3.24's setupMultiBodyContactConstraint (normal and friction rows) and
// setupMultiBodyTorsionalFrictionConstraint (rolling friction: an angular row about dir), for a
// pair of the robot and a static collision object, without articulated warm starting (not set by
// BulletRobot). Only the row's response differs: M⁻¹Jᵀ from the step's mobility instead of an
// articulated-body pass (calcAccelerationDeltasMultiDof); the same up to rounding.
btMultiBodySolverConstraint& WheelAlignedSolver::addWheelRow(
    btAlignedObjectArray<btMultiBodySolverConstraint>& rows, RowKind kind, const btVector3& dir,
    btPersistentManifold* m, int normal_row, btManifoldPoint& cp, const btContactSolverInfo& info) {
  if (info.m_solverMode & SOLVER_USE_ARTICULATED_WARMSTARTING)
    throw std::logic_error("WheelAlignedSolver: articulated warm starting");
  auto* col0 = const_cast<btCollisionObject*>(m->getBody0());
  auto* col1 = const_cast<btCollisionObject*>(m->getBody1());
  const btMultiBodyLinkCollider* fa = btMultiBodyLinkCollider::upcast(col0);
  const btMultiBodyLinkCollider* fb = btMultiBodyLinkCollider::upcast(col1);
  if (fa && fb) throw std::logic_error("WheelAlignedSolver: a contact between two multibody links");
  const bool robot_is_a = fa != nullptr;
  const btMultiBodyLinkCollider* robot = robot_is_a ? fa : fb;
  btMultiBody* mb = robot->m_multiBody;
  const int other = getOrInitSolverBody(robot_is_a ? *col1 : *col0, info.m_timeStep);
  if (m_tmpSolverBodyPool[other].m_originalBody)
    throw std::logic_error("WheelAlignedSolver: a wheel against a moving rigid body");

  btMultiBodySolverConstraint& c = rows.expandNonInitializing();
  c.m_orgConstraint = nullptr;
  c.m_orgDofIndex = -1;
  c.m_frictionIndex = normal_row;
  c.m_solverBodyIdA = robot_is_a ? -1 : other;
  c.m_solverBodyIdB = robot_is_a ? other : -1;
  c.m_multiBodyA = robot_is_a ? mb : nullptr;
  c.m_linkA = robot_is_a ? robot->m_link : -1;
  c.m_multiBodyB = robot_is_a ? nullptr : mb;
  c.m_linkB = robot_is_a ? -1 : robot->m_link;
  c.m_originalContactPoint = &cp;

  // The row's Jacobian on the robot's side, along dir for A and −dir for B; its response.
  const double s = robot_is_a ? 1.0 : -1.0;
  const int ndof = mb->getNumDofs() + 6;
  const btVector3& p_robot = robot_is_a ? cp.getPositionWorldOnA() : cp.getPositionWorldOnB();
  int& vel_index = robot_is_a ? c.m_deltaVelAindex : c.m_deltaVelBindex;
  vel_index = mb->getCompanionId();
  if (vel_index < 0) {
    vel_index = m_data.m_deltaVelocities.size();
    mb->setCompanionId(vel_index);
    m_data.m_deltaVelocities.resize(m_data.m_deltaVelocities.size() + ndof);
  }
  const int jac_index = m_data.m_jacobians.size();
  (robot_is_a ? c.m_jacAindex : c.m_jacBindex) = jac_index;
  m_data.m_jacobians.resize(jac_index + ndof);
  m_data.m_deltaVelocitiesUnitImpulse.resize(jac_index + ndof);
  btScalar* jac = &m_data.m_jacobians[jac_index];
  btScalar* response = &m_data.m_deltaVelocitiesUnitImpulse[jac_index];
  const btVector3 zero(0, 0, 0);
  if (kind == RowKind::Rolling)
    MultiBodyMobility::jacobian(*mb, robot->m_link, p_robot, zero, s * dir, jac);
  else
    MultiBodyMobility::jacobian(*mb, robot->m_link, p_robot, s * dir, zero, jac);
  mobility_->apply(jac, response);

  // The two sides' terms as Bullet keeps them (used in its write-back of constraint forces).
  if (kind == RowKind::Rolling) {
    c.m_relpos1CrossNormal = dir;
    c.m_relpos2CrossNormal = -dir;
    c.m_contactNormal1 = c.m_contactNormal2 = zero;
  } else {
    const btVector3 o_robot = robot->m_link < 0
                                  ? mb->getBasePos()
                                  : mb->getLink(robot->m_link).m_cachedWorldTransform.getOrigin();
    const btVector3 o_other = m_tmpSolverBodyPool[other].getWorldTransform().getOrigin();
    const btVector3 r1 =
        robot_is_a ? cp.getPositionWorldOnA() - o_robot : cp.getPositionWorldOnA() - o_other;
    const btVector3 r2 =
        robot_is_a ? cp.getPositionWorldOnB() - o_other : cp.getPositionWorldOnB() - o_robot;
    c.m_relpos1CrossNormal = r1.cross(dir);
    c.m_relpos2CrossNormal = -r2.cross(dir);
    c.m_contactNormal1 = dir;
    c.m_contactNormal2 = -dir;
  }
  (robot_is_a ? c.m_angularComponentB : c.m_angularComponentA) = zero;  // static side

  // CFM and ERP: the contact's stiffness and damping for the normal row (cfm = 1/(dt·k + d),
  // erp = dt·k/(dt·k + d)), the solver's for friction, the global CFM for rolling friction.
  double cfm = info.m_globalCfm, erp = info.m_erp2;
  if (kind == RowKind::Friction) {
    cfm = info.m_frictionCFM;
    erp = info.m_frictionERP;
  } else if (kind == RowKind::Normal) {
    if (cp.m_contactPointFlags &
        (BT_CONTACT_FLAG_HAS_CONTACT_CFM | BT_CONTACT_FLAG_HAS_CONTACT_ERP)) {
      if (cp.m_contactPointFlags & BT_CONTACT_FLAG_HAS_CONTACT_CFM) cfm = cp.m_contactCFM;
      if (cp.m_contactPointFlags & BT_CONTACT_FLAG_HAS_CONTACT_ERP) erp = cp.m_contactERP;
    } else if (cp.m_contactPointFlags & BT_CONTACT_FLAG_CONTACT_STIFFNESS_DAMPING) {
      const double denom = std::max<double>(
          info.m_timeStep * cp.m_combinedContactStiffness1 + cp.m_combinedContactDamping1,
          SIMD_EPSILON);
      cfm = 1 / denom;
      erp = info.m_timeStep * cp.m_combinedContactStiffness1 / denom;
    }
  }
  if (kind != RowKind::Rolling) cfm *= 1 / info.m_timeStep;  // Bullet's evaluation order
  double denom = 0, rel_vel = 0;
  for (int i = 0; i < ndof; ++i) {
    denom += jac[i] * response[i];
    rel_vel += mb->getVelocityVector()[i] * jac[i];
  }
  const double d = denom + cfm;
  c.m_jacDiagABInv = d > SIMD_EPSILON ? info.m_sor / d : 0;

  double positional_error = 0, velocity_error = -rel_vel;
  switch (kind) {
    case RowKind::Normal: {
      const double restitution = std::max<double>(
          restitutionCurve(rel_vel, cp.m_combinedRestitution, info.m_restitutionVelocityThreshold),
          0);
      velocity_error += restitution;
      const double distance = cp.getDistance() + info.m_linearSlop;
      if (distance > 0)
        velocity_error -= distance / info.m_timeStep;
      else
        positional_error = -distance * erp / info.m_timeStep;
      c.m_friction = cp.m_combinedFriction;
      c.m_lowerLimit = 0;
      c.m_upperLimit = 1e10f;
      break;
    }
    case RowKind::Friction: {
      const double distance = cp.m_contactPointFlags & BT_CONTACT_FLAG_FRICTION_ANCHOR
                                  ? (cp.getPositionWorldOnA() - cp.getPositionWorldOnB()).dot(dir)
                                  : 0.0;
      positional_error = -distance * erp / info.m_timeStep;
      c.m_friction = cp.m_combinedFriction;
      c.m_lowerLimit = -c.m_friction;
      c.m_upperLimit = c.m_friction;
      break;
    }
    case RowKind::Rolling:
      c.m_friction = cp.m_combinedRollingFriction;
      c.m_lowerLimit = -c.m_friction;
      c.m_upperLimit = c.m_friction;
      break;
  }
  c.m_rhs = positional_error * c.m_jacDiagABInv + velocity_error * c.m_jacDiagABInv;
  c.m_rhsPenetration = 0;
  c.m_cfm = cfm * c.m_jacDiagABInv;
  c.m_appliedImpulse = 0;
  c.m_appliedPushImpulse = 0;
  return c;
}

// Row i's Jacobian and its velocity change per unit impulse (M⁻¹Jᵀ) on the robot's side of the
// row; the other side is static (the floor) and moves not.
WheelAlignedSolver::DenseRow WheelAlignedSolver::denseRow(btMultiBodySolverConstraint& c) {
  if (c.m_multiBodyA && c.m_multiBodyB)
    throw std::logic_error("WheelAlignedSolver: a contact between two multibody links");
  btMultiBody* body = c.m_multiBodyA ? c.m_multiBodyA : c.m_multiBodyB;
  if (!body) throw std::logic_error("WheelAlignedSolver: a contact without the robot");
  if (body_ && body != body_) throw std::logic_error("WheelAlignedSolver: a second multibody");
  body_ = body;
  const int at = c.m_multiBodyA ? c.m_jacAindex : c.m_jacBindex;
  return {&c, &m_data.m_jacobians[at], &m_data.m_deltaVelocitiesUnitImpulse[at]};
}

// A coupling row between two links of the robot: J = J_A + J_B and M⁻¹Jᵀ = M⁻¹J_Aᵀ + M⁻¹J_Bᵀ over
// the robot's degrees of freedom (the row's velocity is J_A·v + J_B·v, its impulse moves both).
WheelAlignedSolver::DenseRow WheelAlignedSolver::couplingRow(btMultiBodySolverConstraint& c,
                                                             size_t slot) {
  if (!c.m_multiBodyA || c.m_multiBodyA != c.m_multiBodyB || (body_ && c.m_multiBodyA != body_))
    throw std::logic_error("WheelAlignedSolver: a joint constraint off the robot");
  body_ = c.m_multiBodyA;
  const int dofs = body_->getNumDofs() + 6;
  const size_t size = 2 * static_cast<size_t>(dofs);
  if (slot == 0)
    coupling_.assign(size * static_cast<size_t>(m_multiBodyNonContactConstraints.size()), 0);
  btScalar* jac = &coupling_[size * slot];
  btScalar* deltas = jac + dofs;
  for (int k = 0; k < dofs; ++k) {
    jac[k] = m_data.m_jacobians[c.m_jacAindex + k] + m_data.m_jacobians[c.m_jacBindex + k];
    deltas[k] = m_data.m_deltaVelocitiesUnitImpulse[c.m_jacAindex + k] +
                m_data.m_deltaVelocitiesUnitImpulse[c.m_jacBindex + k];
  }
  return {&c, jac, deltas};
}

// Bullet's projected Gauss-Seidel row update (btMultiBodyConstraintSolver's generic row: the
// impulse change from the row's rhs, its CFM and the velocity change so far, clamped to its
// limits), on the Delassus form: the velocity change of every row is kept in u = A·λ.
btScalar WheelAlignedSolver::solveRow(int i) {
  btMultiBodySolverConstraint& c = *rows_[i].c;
  const double delta_raw = c.m_rhs - c.m_appliedImpulse * c.m_cfm - c.m_jacDiagABInv * u_[i];
  const double next = std::clamp(c.m_appliedImpulse + delta_raw, c.m_lowerLimit, c.m_upperLimit);
  const double delta = next - c.m_appliedImpulse;
  c.m_appliedImpulse = next;
  addImpulse(i, delta);
  return delta / c.m_jacDiagABInv;
}

void WheelAlignedSolver::addImpulse(int j, double delta) {
  const int n = static_cast<int>(rows_.size());
  const double* a = &A_[static_cast<size_t>(j) * n];  // column j (A is symmetric)
  for (int i = 0; i < n; ++i) u_[i] += a[i] * delta;
}

btScalar WheelAlignedSolver::solveWheelFriction(const Pending& p) {
  const int ia = dense_friction_ + p.friction_row, ib = ia + 1;
  btMultiBodySolverConstraint& along = *rows_[ia].c;
  btMultiBodySolverConstraint& across = *rows_[ib].c;
  const int n = static_cast<int>(rows_.size());
  Eigen::Matrix2d W;  // slip velocity change per unit impulse of the two rows [1/kg]
  W << A_[ia * n + ia], A_[ia * n + ib], A_[ib * n + ia], A_[ib * n + ib];
  const Eigen::Vector2d lambda(along.m_appliedImpulse, across.m_appliedImpulse);
  const Eigen::Vector2d slip = p.free_slip + Eigen::Vector2d(u_[ia], u_[ib]);
  const double mu = along.m_friction;  // the combined wheel × floor friction
  const double mu_long = law_ == ContactLaw::Ellipse ? longitudinal_ratio_ * mu : mu;
  const Eigen::Vector2d next = frictionImpulse(
      law_, lambda, slip, W, m_multiBodyNormalContactConstraints[p.normal_row].m_appliedImpulse,
      mu_long, mu, slip_velocity_m_s_);
  const Eigen::Vector2d delta = next - lambda;
  addImpulse(ia, delta[0]);
  addImpulse(ib, delta[1]);
  along.m_appliedImpulse = next[0];
  across.m_appliedImpulse = next[1];
  // Bullet's residual: the velocity change the update made, per row.
  return std::max(std::abs(delta[0] * W(0, 0)), std::abs(delta[1] * W(1, 1)));
}

// The iteration of Bullet's multibody solver in its sequence (normal rows, Bullet's other friction
// rows, then the wheels' friction pairs as blocks), with Bullet's early exit on the residual, run
// on the Delassus matrix A = J·M⁻¹·Jᵀ of the step's rows instead of the multibody's velocity
// vector: A is built once from the rows Bullet set up (their Jacobians and M⁻¹Jᵀ), a row update
// then costs O(rows) instead of two passes over the robot's degrees of freedom, and the velocity
// change Σ M⁻¹Jᵀ·λ is applied once at the end. The same arithmetic as row by row, up to rounding.
btScalar WheelAlignedSolver::solveGroupCacheFriendlyIterations(
    btCollisionObject** /*bodies*/, int /*numBodies*/, btPersistentManifold** /*manifolds*/,
    int /*numManifolds*/, btTypedConstraint** /*constraints*/, int /*numConstraints*/,
    const btContactSolverInfo& info, btIDebugDraw* /*debugDrawer*/) {
  if (m_tmpSolverContactConstraintPool.size() || m_tmpSolverNonContactConstraintPool.size())
    throw std::logic_error("WheelAlignedSolver: rigid bodies or typed constraints in the world");
  rows_.clear();
  body_ = nullptr;
  for (int i = 0; i < m_multiBodyNormalContactConstraints.size(); ++i)
    rows_.push_back(denseRow(m_multiBodyNormalContactConstraints[i]));
  dense_friction_ = static_cast<int>(rows_.size());
  for (int i = 0; i < m_multiBodyFrictionContactConstraints.size(); ++i)
    rows_.push_back(denseRow(m_multiBodyFrictionContactConstraints[i]));
  dense_coupling_ = static_cast<int>(rows_.size());
  for (int i = 0; i < m_multiBodyNonContactConstraints.size(); ++i)
    rows_.push_back(couplingRow(m_multiBodyNonContactConstraints[i], static_cast<size_t>(i)));
  const int n = static_cast<int>(rows_.size());
  if (n == 0) return 0;
  const int dofs = body_->getNumDofs() + 6;
  // Every entry is written. A wheel row's Jacobian has 7 non-zero entries of 10 (the base's six
  // and its wheel's); the sums skip the zero terms, which leaves them as they are.
  A_.resize(static_cast<size_t>(n) * n);
  for (int i = 0; i < n; ++i) {
    nonzero_.clear();
    for (int k = 0; k < dofs; ++k)
      if (rows_[i].jac[k] != 0) nonzero_.push_back(k);
    for (int j = i; j < n; ++j) {
      double s = 0;
      for (const int k : nonzero_) s += rows_[i].jac[k] * rows_[j].deltas[k];
      A_[static_cast<size_t>(i) * n + j] = A_[static_cast<size_t>(j) * n + i] = s;
    }
  }
  // A coupling's effective mass: Bullet's (fillMultiBodyConstraint) sums its two sides' own and
  // leaves out their cross term, which two links of one body have; the row's own is 1/A_ii, and
  // its rhs the same velocity error times it.
  for (int i = dense_coupling_; i < n; ++i) {
    btMultiBodySolverConstraint& c = *rows_[i].c;
    const double velocity_error = c.m_rhs / c.m_jacDiagABInv;
    c.m_jacDiagABInv = 1 / A_[static_cast<size_t>(i) * n + i];
    c.m_rhs = velocity_error * c.m_jacDiagABInv;
  }
  // Impulses Bullet's setup applied to the robot already (none unless its articulated warm
  // start is on); the velocity change still to apply at the end is that of λ − start_.
  start_.resize(n);
  u_.assign(n, 0.0);
  for (int j = 0; j < n; ++j) start_[j] = rows_[j].c->m_appliedImpulse;
  // Warm start: each wheel contact's rows from the impulses its manifold point kept from the
  // previous step (Bullet writes the normal and friction ones back into the point; rolling
  // friction is kept here, per wheel). The load and the slip change little in 1 ms, so the
  // iteration starts near its fixed point and the residual test below ends it early; where it
  // converges, the warm start does not change the solution, only how soon it is found.
  for (const Pending& p : pending_) {
    const auto* cp = static_cast<const btManifoldPoint*>(
        m_multiBodyNormalContactConstraints[p.normal_row].m_originalContactPoint);
    rows_[p.normal_row].c->m_appliedImpulse = cp->m_appliedImpulse;
    rows_[dense_friction_ + p.friction_row].c->m_appliedImpulse = cp->m_appliedImpulseLateral1;
    rows_[dense_friction_ + p.friction_row + 1].c->m_appliedImpulse = cp->m_appliedImpulseLateral2;
    if (p.torsional_row >= 0)
      rows_[dense_friction_ + p.torsional_row].c->m_appliedImpulse =
          rolling_warm_start_[records_[p.record].wheel];
  }
  for (int i = dense_coupling_; i < n; ++i)  // a coupling from its impulse of the last step
    rows_[i].c->m_appliedImpulse =
        rows_[i].c->m_orgConstraint->getAppliedImpulse(rows_[i].c->m_orgDofIndex);
  for (int j = 0; j < n; ++j)
    if (rows_[j].c->m_appliedImpulse != 0) addImpulse(j, rows_[j].c->m_appliedImpulse);
  btScalar r2 = 0;
  int iteration = 0;
  while (iteration < info.m_numIterations) {
    ++iteration;
    r2 = 0;
    auto residual = [&r2](btScalar r) { r2 = btMax(r2, r * r); };
    for (int i = 0; i < dense_friction_; ++i) residual(solveRow(i));
    // Bullet's friction rows other than the wheels' sliding pairs: rolling friction, chassis
    // contacts, bounded by μ times their normal row's impulse.
    for (int i = dense_friction_; i < dense_coupling_; ++i) {
      btMultiBodySolverConstraint& c = *rows_[i].c;
      if (is_wheel_row_[i - dense_friction_]) continue;
      const btScalar normal =
          m_multiBodyNormalContactConstraints[c.m_frictionIndex].m_appliedImpulse;
      if (normal <= 0) continue;
      c.m_lowerLimit = -c.m_friction * normal;
      c.m_upperLimit = c.m_friction * normal;
      residual(solveRow(i));
    }
    for (const Pending& p : pending_) residual(solveWheelFriction(p));
    // The couplings last: unbounded, each leaves its own velocity error at zero, so at the exit
    // a chain holds its wheels at one speed but for the other chain's last change.
    for (int i = dense_coupling_; i < n; ++i) residual(solveRow(i));
    if (r2 <= info.m_leastSquaresResidualThreshold) break;
  }
  iterations_ += iteration;
  ++solves_;
  // The velocity change of the impulses found, on the robot (Bullet adds it to the velocities
  // after the solve, btMultiBody::processDeltaVeeMultiDof2).
  dv_.assign(dofs, 0.0);
  for (int j = 0; j < n; ++j) {
    const double d = rows_[j].c->m_appliedImpulse - start_[j];
    for (int k = 0; k < dofs; ++k) dv_[k] += rows_[j].deltas[k] * d;
  }
  body_->applyDeltaVeeMultiDof2(dv_.data(), 1);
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
    if (p.torsional_row >= 0) {
      const double rolling =
          m_multiBodyFrictionContactConstraints[p.torsional_row].m_appliedImpulse;
      r.rolling_friction_impulse_Nm_s = s * rolling;
      rolling_warm_start_[r.wheel] = rolling;
    }
  }
  pending_.clear();
  return btMultiBodyConstraintSolver::solveGroupCacheFriendlyFinish(bodies, count, info);
}

}  // namespace amr
