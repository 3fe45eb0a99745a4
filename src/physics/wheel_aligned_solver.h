// Bullet's multibody contact solver with the two friction rows of every wheel contact aligned with
// the wheel (rolling direction, axle direction) instead of world axes, and solved together, as
// one 2D impulse, under the scenario's contact law (friction_law.h) at every iteration.
//
// Why aligned: Debian's Bullet 3.24 sets multibody friction directions with btPlaneSpace1 of the
// contact normal, i.e. fixed world axes, overwriting user directions. With pyramid friction that
// makes a turn depend on the robot's heading (a 4-fold oscillation of the yaw rate). Aligned rows
// make the longitudinal bound act along the wheel and the lateral one across it, whatever the
// heading (for the circle it only names the components).
//
// Why its own iteration: Bullet's row loop solves friction rows one by one (pyramid) or clips a
// pair radially after solving each alone (its implicit cone), which is not Coulomb's law for a
// wheel (see friction_law.h). The iteration here is Bullet's sequence (normal rows, Bullet's
// other friction rows) with the wheels' friction pairs then solved as blocks. Rolling friction
// stays a single row (Bullet's pyramid mode files it among the friction rows).
//
// Why dense: the world holds one multibody (the robot) against static bodies, so the step's rows
// (16 for four wheel contacts) couple only through the robot's 10 degrees of freedom. The solver
// builds the Delassus matrix A = J·M⁻¹·Jᵀ once from the step's rows and iterates on it; the same
// Gauss-Seidel arithmetic as Bullet's row loop at a tenth of its cost (measured with callgrind:
// the iterations were 46 % of a step).
//
// Why its own row setup for the wheels: Bullet sets up each row with one articulated-body pass
// for its response M⁻¹Jᵀ and one pass over the link's chain for its Jacobian (together 47 % of a
// step after the dense iteration). The wheel rows here are Bullet's rows, field by field, with
// M⁻¹ kept for the step (multibody_mobility.h: measured with Bullet's pass once for a robot on
// round wheels) and the Jacobian from the link's world transform. Chassis contacts keep Bullet's
// own setup.
//
// Joint couplings (btMultiBodyGearConstraint rows between two links of the robot) are rows of the
// same iteration, solved last in each (Bullet solves its non-contact rows first; last, a chain
// holds at the exit but for the other chain's last change, the contacts to the residual).
//
// It also records, per wheel contact, the impulses the solver found (normal, the two friction
// rows and rolling friction about the axle), which Bullet does not keep for rolling friction.
#pragma once

#include <BulletDynamics/Featherstone/btMultiBodyConstraintSolver.h>

#include <Eigen/Core>
#include <optional>
#include <vector>

#include "analytic/contact_law.h"
#include "physics/multibody_mobility.h"

class btMultiBodyLinkCollider;

namespace amr {

struct WheelContactRecord {
  int wheel = -1;                   // amrtwin wheel index
  btVector3 lever_arm;              // [m] wheel centre to the contact point when found, world axes
  btVector3 normal_on_wheel;        // unit, from the floor into the wheel
  btVector3 dir_rolling, dir_axle;  // unit friction directions, world
  double normal_impulse_N_s = 0;    // along normal_on_wheel
  double rolling_impulse_N_s = 0;   // friction impulse on the wheel along dir_rolling
  double lateral_impulse_N_s = 0;   // ... along dir_axle
  double rolling_friction_impulse_Nm_s = 0;  // angular impulse on the wheel about dir_axle
};

class WheelAlignedSolver : public btMultiBodyConstraintSolver {
 public:
  // colliders[k] is wheel k's collider. Wheels touch only static bodies (the floor).
  // The robot is finalised (its links and colliders set up).
  void setWheels(const std::vector<const btMultiBodyLinkCollider*>& colliders);
  // slip_velocity_m_s: the slip law's v_s (analytic/slip_law.h; 0: Coulomb's law).
  void setFrictionLaw(ContactLaw law, double longitudinal_friction_ratio,
                      double slip_velocity_m_s) {
    law_ = law;
    longitudinal_ratio_ = longitudinal_friction_ratio;
    slip_velocity_m_s_ = slip_velocity_m_s;
  }
  const std::vector<WheelContactRecord>& records() const { return records_; }
  void clearRecords() { records_.clear(); }
  // Iterations per solve so far [-]: the solver stops when the last iteration changed no row's
  // velocity by more than √(btContactSolverInfo::m_leastSquaresResidualThreshold).
  double meanIterations() const {
    return solves_ ? static_cast<double>(iterations_) / static_cast<double>(solves_) : 0;
  }

 protected:
  void convertContacts(btPersistentManifold** manifolds, int count,
                       const btContactSolverInfo& info) override;
  btScalar solveGroupCacheFriendlyIterations(btCollisionObject** bodies, int numBodies,
                                             btPersistentManifold** manifolds, int numManifolds,
                                             btTypedConstraint** constraints, int numConstraints,
                                             const btContactSolverInfo& info,
                                             btIDebugDraw* debugDrawer) override;
  btScalar solveGroupCacheFriendlyFinish(btCollisionObject** bodies, int count,
                                         const btContactSolverInfo& info) override;

 private:
  struct Pending {
    size_t record;
    int normal_row, friction_row;  // friction_row and friction_row + 1: along, across the wheel
    int torsional_row;             // rolling friction about the axle, −1 when absent
    bool wheel_is_a;
    Eigen::Vector2d free_slip;  // slip velocity before any contact impulse [m/s]
  };
  void convertWheelContact(btPersistentManifold* m, int wheel, bool wheel_is_a,
                           const btContactSolverInfo& info);
  // A wheel contact row as Bullet's setupMultiBodyContactConstraint and
  // setupMultiBodyTorsionalFrictionConstraint set it up (the robot on one side, the static floor
  // on the other), with the row's response M⁻¹Jᵀ from the step's mobility.
  enum class RowKind { Normal, Friction, Rolling };
  btMultiBodySolverConstraint& addWheelRow(btAlignedObjectArray<btMultiBodySolverConstraint>& rows,
                                           RowKind kind, const btVector3& dir,
                                           btPersistentManifold* m, int normal_row,
                                           btManifoldPoint& cp, const btContactSolverInfo& info);
  int wheelOf(const btCollisionObject* o) const;
  // One row of the step's Delassus form: its Jacobian and M⁻¹Jᵀ on the robot's side [10 dofs].
  struct DenseRow {
    btMultiBodySolverConstraint* c;
    const btScalar* jac;
    const btScalar* deltas;
  };
  DenseRow denseRow(btMultiBodySolverConstraint& c);
  btScalar solveRow(int i);
  void addImpulse(int row, double delta_N_s);
  btScalar solveWheelFriction(const Pending& p);

  ContactLaw law_ = ContactLaw::Circle;
  double longitudinal_ratio_ = 1.0;
  double slip_velocity_m_s_ = 0;  // [m/s]
  std::vector<const btMultiBodyLinkCollider*> wheels_;
  std::optional<MultiBodyMobility> mobility_;  // the robot's
  bool mobility_updated_ = false;              // for this step
  std::vector<WheelContactRecord> records_;
  std::vector<Pending> pending_;
  std::vector<char> is_wheel_row_;  // per row of m_multiBodyFrictionContactConstraints
  // The step's Delassus form (solveGroupCacheFriendlyIterations): rows (the normal rows, then
  // from dense_friction_ on the friction rows), A = J·M⁻¹·Jᵀ row-major [1/kg or 1/(kg·m²)], the
  // rows' velocity change u = A·λ, the impulses the iteration started from, and the robot's
  // velocity change at the end.
  btMultiBody* body_ = nullptr;
  std::vector<DenseRow> rows_;
  int dense_friction_ = 0;
  std::vector<double> A_, u_, start_, dv_;
  std::vector<int> nonzero_;  // scratch: the dofs of a row's non-zero Jacobian entries
  std::vector<double> rolling_warm_start_;  // per wheel: the last rolling-friction impulse [N·m·s]
  long iterations_ = 0, solves_ = 0;

  // Joint couplings between two links of the robot (a per-side drive's chain, a
  // btMultiBodyGearConstraint: bullet_robot.h), rows_ from dense_coupling_ on. Bullet files each
  // row's two sides apart; here a row is their sum: its Jacobian, then its M⁻¹Jᵀ, per row.
  DenseRow couplingRow(btMultiBodySolverConstraint& c, size_t slot);
  int dense_coupling_ = 0;
  std::vector<btScalar> coupling_;
};

}  // namespace amr
