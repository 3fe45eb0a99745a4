// Bullet's multibody contact solver with the two friction rows of every wheel contact aligned with
// the wheel (rolling direction, axle direction) instead of world axes.
//
// Why: Debian's Bullet 3.24 sets multibody friction directions with btPlaneSpace1 of the contact
// normal, i.e. fixed world axes, overwriting user directions. With pyramid friction that makes a
// turn depend on the robot's heading (a 4-fold oscillation of the yaw rate); the implicit cone
// instead collapsed in-place rotation. Aligned rows make the lateral bound μN act across the wheel
// and the longitudinal one along it, whatever the heading.
//
// It also records, per wheel contact, the impulses the solver found (normal, the two friction
// rows and rolling friction about the axle), which Bullet does not keep for rolling friction.
#pragma once

#include <BulletDynamics/Featherstone/btMultiBodyConstraintSolver.h>

#include <vector>

class btMultiBodyLinkCollider;

namespace amr {

struct WheelContactRecord {
  int wheel = -1;                 // amrtwin wheel index
  btVector3 lever_arm;            // [m] wheel centre to the contact point when found, world axes
  btVector3 normal_on_wheel;      // unit, from the floor into the wheel
  btVector3 dir_rolling, dir_axle;  // unit friction directions, world
  double normal_impulse_N_s = 0;  // along normal_on_wheel
  double rolling_impulse_N_s = 0;      // friction impulse on the wheel along dir_rolling
  double lateral_impulse_N_s = 0;      // ... along dir_axle
  double rolling_friction_impulse_Nm_s = 0;  // angular impulse on the wheel about dir_axle
};

class WheelAlignedSolver : public btMultiBodyConstraintSolver {
 public:
  // colliders[k] is wheel k's collider.
  void setWheels(const std::vector<const btMultiBodyLinkCollider*>& colliders) { wheels_ = colliders; }
  const std::vector<WheelContactRecord>& records() const { return records_; }
  void clearRecords() { records_.clear(); }

 protected:
  void convertContacts(btPersistentManifold** manifolds, int count, const btContactSolverInfo& info) override;
  btScalar solveGroupCacheFriendlyFinish(btCollisionObject** bodies, int count,
                                         const btContactSolverInfo& info) override;

 private:
  struct RowRef {
    btMultiBodyConstraintArray* array = nullptr;  // null when absent
    int row = 0;
  };
  struct Pending {
    size_t record;
    int normal_row, friction_row;  // friction_row and friction_row + 1: along, across the wheel
    RowRef torsional;              // rolling friction about the axle
    bool wheel_is_a;
  };
  void convertWheelContact(btPersistentManifold* m, int wheel, bool wheel_is_a, const btContactSolverInfo& info);
  int wheelOf(const btCollisionObject* o) const;

  std::vector<const btMultiBodyLinkCollider*> wheels_;
  std::vector<WheelContactRecord> records_;
  std::vector<Pending> pending_;
};

}  // namespace amr
