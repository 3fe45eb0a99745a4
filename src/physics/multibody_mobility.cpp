#include "physics/multibody_mobility.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

namespace amr {
namespace {

// A link's mass distribution turns into itself about its joint axis a (link axes): CoM on the
// axis and the diagonal inertia I commuting with a rotation about a, i.e. I·[a]× = [a]×·I, whose
// off-diagonal terms are (I_j − I_k)·a_l. Relative tolerance 1e-12 of the trace: an asymmetry
// that small changes M⁻¹ by about as much, far below the contact solver's tolerance (1e-10 m²/s²
// on squared velocities, PhysicsSettings::solver_residual_m2_s2); CoM within a picometre.
bool axisymmetric(const btMultibodyLink& l) {
  constexpr double kInertiaTolerance = 1e-12;  // [-] of the trace
  constexpr double kComOffAxis_m = 1e-12;
  const btVector3 a = l.getAxisTop(0).normalized();
  const btVector3& I = l.m_inertiaLocal;
  const double tol = kInertiaTolerance * (I.x() + I.y() + I.z());
  return std::abs((I.x() - I.y()) * a.z()) <= tol && std::abs((I.x() - I.z()) * a.y()) <= tol &&
         std::abs((I.y() - I.z()) * a.x()) <= tol && l.m_dVector.cross(a).length() <= kComOffAxis_m;
}

bool constantMassMatrix(const btMultiBody& body) {
  for (int i = 0; i < body.getNumLinks(); ++i) {
    const btMultibodyLink& l = body.getLink(i);
    if (l.m_parent != -1) return false;
    if (l.m_jointType == btMultibodyLink::eFixed) continue;
    if (l.m_jointType != btMultibodyLink::eRevolute || !axisymmetric(l)) return false;
  }
  return true;
}

}  // namespace

MultiBodyMobility::MultiBodyMobility(const btMultiBody& body)
    : n_(6 + body.getNumDofs()),
      constant_(constantMassMatrix(body)),
      Minv_L_(static_cast<size_t>(n_) * n_),
      x_(n_) {}

namespace {
// v[0..2] and v[3..5] (angular, linear) rotated by R, the rest as it is.
void rotateBase(const btMatrix3x3& R, double* v, size_t stride) {
  for (size_t k = 0; k < 6; k += 3) {
    const btVector3 w = R * btVector3(v[k * stride], v[(k + 1) * stride], v[(k + 2) * stride]);
    v[k * stride] = w.x(), v[(k + 1) * stride] = w.y(), v[(k + 2) * stride] = w.z();
  }
}
}  // namespace

void MultiBodyMobility::update(const btMultiBody& body) {
  R_ = btMatrix3x3(body.getWorldToBaseRot());
  if (constant_ && measured_) return;
  // Column j of M_W⁻¹ is the response to the unit impulse e_j; M_L⁻¹ = T·M_W⁻¹·Tᵀ, formed as
  // T·(column) for each column, then the same on the rows.
  btAlignedObjectArray<btScalar> scratch_r;
  btAlignedObjectArray<btVector3> scratch_v;
  const size_t n = static_cast<size_t>(n_);
  std::vector<btScalar> e(n, 0.0);
  for (size_t j = 0; j < n; ++j) {
    e[j] = 1;
    body.calcAccelerationDeltasMultiDof(e.data(), &Minv_L_[j * n], scratch_r, scratch_v);
    e[j] = 0;
    rotateBase(R_, &Minv_L_[j * n], 1);
  }
  for (size_t i = 0; i < n; ++i) rotateBase(R_, &Minv_L_[i], n);
  measured_ = true;
}

// M_W⁻¹·f = Tᵀ·M_L⁻¹·(T·f), the product over the non-zero entries of T·f (a wheel's row has
// seven of ten: the base's six and its own wheel's).
void MultiBodyMobility::apply(const btScalar* f, btScalar* out) {
  const size_t n = static_cast<size_t>(n_);
  std::copy(f, f + n, x_.begin());
  rotateBase(R_, x_.data(), 1);
  std::fill(out, out + n, 0.0);
  for (size_t j = 0; j < n; ++j) {
    if (x_[j] == 0) continue;
    const double* col = &Minv_L_[j * n];
    for (size_t i = 0; i < n; ++i) out[i] += col[i] * x_[j];
  }
  rotateBase(R_.transpose(), out, 1);
}

void MultiBodyMobility::jacobian(const btMultiBody& body, int link, const btVector3& p,
                                 const btVector3& n_lin, const btVector3& n_ang, btScalar* jac) {
  const btVector3 base = (p - body.getBasePos()).cross(n_lin) + n_ang;
  for (int k = 0; k < 3; ++k) jac[k] = base[k], jac[3 + k] = n_lin[k];
  std::fill(jac + 6, jac + 6 + body.getNumDofs(), 0.0);
  if (link < 0) return;
  const btMultibodyLink& l = body.getLink(link);
  if (l.m_parent != -1)
    throw std::logic_error("MultiBodyMobility::jacobian: a link not hanging on the base");
  if (l.m_jointType == btMultibodyLink::eFixed) return;
  if (l.m_jointType != btMultibodyLink::eRevolute)
    throw std::logic_error("MultiBodyMobility::jacobian: a joint neither fixed nor revolute");
  // The joint turns the link about its axis a through the pivot: a point p moves at
  // a × (p − pivot) per unit joint speed, the link turns at a.
  const btMatrix3x3& R_WL = l.m_cachedWorldTransform.getBasis();
  const btVector3 a = R_WL * l.getAxisTop(0);
  const btVector3 pivot = l.m_cachedWorldTransform.getOrigin() - R_WL * l.m_dVector;
  jac[6 + l.m_dofOffset] = n_lin.dot(a.cross(p - pivot)) + n_ang.dot(a);
}

}  // namespace amr
