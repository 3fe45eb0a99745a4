#include "physics/bullet_robot.h"

#include <BulletCollision/CollisionShapes/btBoxShape.h>
#include <BulletCollision/CollisionShapes/btCompoundShape.h>
#include <BulletCollision/CollisionShapes/btConvexHullShape.h>
#include <BulletCollision/CollisionShapes/btCylinderShape.h>
#include <BulletCollision/CollisionShapes/btSphereShape.h>
#include <BulletCollision/CollisionShapes/btStaticPlaneShape.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>

#include "common/input_error.h"
#include "model/floor_contact.h"

namespace amr {
namespace {

btVector3 bt(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }
btQuaternion bt(const Eigen::Quaterniond& q) { return {q.x(), q.y(), q.z(), q.w()}; }

// Bullet takes a link's inertia as a diagonal in the link's CoM frame: amrtwin passes the URDF's
// and refuses what would need a rotated principal frame.
btVector3 principalInertia(const LinkDesc& l, const std::string& src) {
  const Eigen::Matrix3d& I = l.inertia_kgm2;
  const double scale = std::max(I.trace(), 1e-12);
  const bool diagonal = std::abs(I(0, 1)) <= 1e-9 * scale && std::abs(I(0, 2)) <= 1e-9 * scale &&
                        std::abs(I(1, 2)) <= 1e-9 * scale;
  const bool aligned = l.inertial_origin.q.angularDistance(Eigen::Quaterniond::Identity()) < 1e-9;
  if (!diagonal || !aligned)
    throw InputError({src, 0, "link '" + l.name + "'.inertial"},
                     "for the physics backend, an inertia diagonal in the link frame (rpy 0, ixy = "
                     "ixz = iyz = 0)");
  return {I(0, 0), I(1, 1), I(2, 2)};
}

// The base's inertia about its CoM in its principal axes C (Bullet's base frame), and the
// rotation link <- C: the identity when the tensor is diagonal in the link frame, else the
// eigenvectors of the full tensor (a right-handed frame).
btVector3 basePrincipalInertia(const LinkDesc& l, btQuaternion& q_LC) {
  const Eigen::Matrix3d R = l.inertial_origin.q.toRotationMatrix();
  const Eigen::Matrix3d I = R * l.inertia_kgm2 * R.transpose();  // in the link axes
  const double scale = std::max(I.trace(), 1e-12);
  if (std::abs(I(0, 1)) <= 1e-9 * scale && std::abs(I(0, 2)) <= 1e-9 * scale &&
      std::abs(I(1, 2)) <= 1e-9 * scale) {
    q_LC = btQuaternion::getIdentity();
    return {I(0, 0), I(1, 1), I(2, 2)};
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(I);
  Eigen::Matrix3d V = eig.eigenvectors();
  if (V.determinant() < 0) V.col(2) = -V.col(2);
  q_LC = bt(Eigen::Quaterniond(V));
  return bt(eig.eigenvalues());
}

}  // namespace

BulletRobot::BulletRobot(const RobotModel& robot, const FloorParams& floor,
                         const PhysicsSettings& s, double g, double dt, const Pose2& start,
                         double rotor_inertia_kgm2, DriveTopology drive)
    : g_(g), dt_(dt) {
  // The floor tilted by θ about the horizontal axis normal to the uphill direction ψ_up: that
  // direction rises at θ, gravity stays −z.
  const double up = floor.grade_heading_rad;
  R_WF_ = btMatrix3x3(floor.grade_rad > 0
                          ? btQuaternion(btVector3(std::sin(up), -std::cos(up), 0), floor.grade_rad)
                          : btQuaternion::getIdentity());
  const RobotDescription& d = robot.description;
  const std::string& src = d.source;
  config_ = std::make_unique<btDefaultCollisionConfiguration>();
  dispatcher_ = std::make_unique<btCollisionDispatcher>(config_.get());
  broadphase_ = std::make_unique<btDbvtBroadphase>();
  solver_ = std::make_unique<WheelAlignedSolver>();
  solver_->setFrictionLaw(s.contact_law, s.longitudinal_friction_ratio, floor.slip_velocity_m_s);
  world_ = std::make_unique<btMultiBodyDynamicsWorld>(dispatcher_.get(), broadphase_.get(),
                                                      solver_.get(), config_.get());
  world_->setGravity(btVector3(0, 0, -g));
  btContactSolverInfo& info = world_->getSolverInfo();
  info.m_numIterations = s.solver_iterations;
  info.m_leastSquaresResidualThreshold = s.solver_residual_m2_s2;
  // Two friction rows a contact, and Bullet's pyramid mode for its row layout (rolling friction a
  // single row among the friction rows); the wheels' pairs are solved under s.contact_law.
  info.m_solverMode |= SOLVER_USE_2_FRICTION_DIRECTIONS | SOLVER_DISABLE_IMPLICIT_CONE_FRICTION;

  // Links: the four wheels first (Bullet link k is amrtwin wheel k), then fixed children.
  const LinkDesc& base = *d.link(d.root_link);
  base_com_offset_L_ = bt(base.inertial_origin.p);
  base_inertia_ = basePrincipalInertia(base, q_LC_);
  const btMatrix3x3 R_CL(q_LC_.inverse());
  std::vector<const JointDesc*> joints;
  for (const WheelInfo& w : robot.wheels)
    for (const auto& j : d.joints)
      if (j.name == w.joint) joints.push_back(&j);
  for (const auto& j : d.joints) {
    if (j.type == JointType::Continuous && j.parent == d.root_link) continue;
    if (j.type != JointType::Fixed || j.parent != d.root_link)
      throw InputError(
          {src, 0, "joint '" + j.name + "'"},
          "for the physics backend, only the four wheel joints and fixed joints on the root");
    joints.push_back(&j);
  }
  base_mass_ = base.mass_kg;
  body_ = std::make_unique<btMultiBody>(static_cast<int>(joints.size()), base_mass_, base_inertia_,
                                        false, false);
  for (size_t i = 0; i < joints.size(); ++i) {
    const JointDesc& j = *joints[i];
    const LinkDesc& l = *d.link(j.child);
    link_mass_.push_back(l.mass_kg);
    link_inertia_.push_back(principalInertia(l, src));
    if (j.type == JointType::Continuous)
      link_inertia_.back() += rotor_inertia_kgm2 / wheelsPerMotor(drive) * bt(j.axis).absolute();
    // Bullet wants the rotation that takes parent-frame (the base's principal C) vectors into
    // this link's frame, and the pivot in C.
    const btQuaternion rot_parent_to_this = bt(j.origin.q).inverse() * q_LC_;
    const btVector3 parent_com_to_pivot = R_CL * (bt(j.origin.p) - base_com_offset_L_);
    const btVector3 pivot_to_com = bt(l.inertial_origin.p);
    if (j.type == JointType::Fixed)
      body_->setupFixed(static_cast<int>(i), l.mass_kg, link_inertia_.back(), -1,
                        rot_parent_to_this, parent_com_to_pivot, pivot_to_com, true);
    else
      body_->setupRevolute(static_cast<int>(i), l.mass_kg, link_inertia_.back(), -1,
                           rot_parent_to_this, bt(j.axis), parent_com_to_pivot, pivot_to_com, true);
  }
  for (int k = 0; k < kWheels; ++k) link_of_wheel_[k] = k;
  body_->finalizeMultiDof();
  body_->setLinearDamping(0);
  body_->setAngularDamping(0);
  body_->setMaxCoordinateVelocity(1000);
  body_->setHasSelfCollision(false);
  body_->setCanSleep(false);

  // Place it: wheels touching the floor (static deflection settles in PhysicsSettings::settle_s).
  const double axle_z = robot.wheel_radius_m - robot.wheels[0].p_B_m.z();
  btQuaternion q_WF;
  R_WF_.getRotation(q_WF);
  const btQuaternion q_WB = q_WF * btQuaternion(btVector3(0, 0, 1), start.theta_rad);
  const btVector3 origin_W = R_WF_ * btVector3(start.x_m, start.y_m, axle_z);
  body_->setBasePos(origin_W + btMatrix3x3(q_WB) * base_com_offset_L_);
  body_->setWorldToBaseRot((q_WB * q_LC_).inverse());
  world_->addMultiBody(body_.get());

  // A link's collision shapes in its Bullet frame: translated to its CoM, and for the base
  // rotated into its principal axes (q_CL); a compound, or the shape itself when it is alone and
  // centred at the CoM (the wheels' spheres), which spares Bullet the compound's dispatch every
  // step (3 % of a step, callgrind).
  auto makeShape = [&](const LinkDesc& l, const btVector3& com_L,
                       const btQuaternion& q_CL) -> btCollisionShape* {
    auto compound = std::make_unique<btCompoundShape>();
    for (const Shape& c : l.collisions) {
      std::unique_ptr<btCollisionShape> child;
      switch (c.type) {
        case ShapeType::Box:
          child = std::make_unique<btBoxShape>(bt(0.5 * c.box_size_m));
          break;
        case ShapeType::Sphere:
          child = std::make_unique<btSphereShape>(c.radius_m);
          break;
        case ShapeType::Cylinder:
          child = std::make_unique<btCylinderShapeZ>(
              btVector3(c.radius_m, c.radius_m, 0.5 * c.length_m));
          break;
        case ShapeType::Mesh: {  // its convex hull (urdf_loader read the vertices)
          auto hull = std::make_unique<btConvexHullShape>();
          for (const Eigen::Vector3d& p : c.hull_points_m) hull->addPoint(bt(p), false);
          hull->recalcLocalAabb();
          hull->optimizeConvexHull();
          child = std::move(hull);
          break;
        }
      }
      const btMatrix3x3 R(q_CL);
      const btTransform at(q_CL * bt(c.origin.q), R * (bt(c.origin.p) - com_L));
      if (l.collisions.size() == 1 && at == btTransform::getIdentity()) {
        shapes_.push_back(std::move(child));
        return shapes_.back().get();
      }
      compound->addChildShape(at, child.get());
      shapes_.push_back(std::move(child));
    }
    shapes_.push_back(std::move(compound));
    return shapes_.back().get();
  };
  // Each link's collider carries its pair with the floor (model/floor_contact.h) and the floor a
  // neutral μ 1 and no rolling or spinning friction: Bullet's own combination (btManifoldResult:
  // μ₀·μ₁, rf₀·μ₁ + rf₁·μ₀, sf₀·μ₁ + sf₁·μ₀, each clamped at 10) then gives every contact point
  // the pair's values. A link without <contact> pairs as ContactParams' defaults, Bullet's own.
  auto addCollider = [&](int link, btCollisionShape* shape, const LinkDesc& l, bool soft) {
    auto col = std::make_unique<btMultiBodyLinkCollider>(body_.get(), link);
    col->setCollisionShape(shape);
    col->setContactProcessingThreshold(0);
    const FloorContact pair = floorContact(l.contact, floor);
    col->setFriction(pair.friction);
    col->setRollingFriction(pair.rolling_friction_m);
    col->setSpinningFriction(pair.spinning_friction_m);
    if (soft)
      col->setContactStiffnessAndDamping(s.contact_stiffness_N_per_m, s.contact_damping_N_s_per_m);
    world_->addCollisionObject(col.get(), btBroadphaseProxy::DefaultFilter,
                               btBroadphaseProxy::AllFilter);
    if (link < 0)
      body_->setBaseCollider(col.get());
    else
      body_->getLink(link).m_collider = col.get();
    objects_.push_back(std::move(col));
  };
  addCollider(-1, makeShape(base, base_com_offset_L_, q_LC_.inverse()), base, base.has_contact);
  std::vector<const btMultiBodyLinkCollider*> wheel_colliders;
  for (size_t i = 0; i < joints.size(); ++i) {
    const LinkDesc& l = *d.link(joints[i]->child);
    addCollider(static_cast<int>(i),
                makeShape(l, bt(l.inertial_origin.p), btQuaternion::getIdentity()), l, true);
    if (static_cast<int>(i) < kWheels)
      wheel_colliders.push_back(static_cast<const btMultiBodyLinkCollider*>(objects_.back().get()));
  }
  solver_->setWheels(wheel_colliders);

  // Per side: the chain, q̇_front + ratio·q̇_rear = 0 with ratio −1 (wheelSpeed is the joint speed
  // of either wheel, + forward). No position term (erp 0): only the speeds are tied. Its impulse
  // is unbounded: a chain that never slips.
  if (drive == DriveTopology::PerSide)
    for (const auto& [front, rear] :
         {std::pair{kFrontLeft, kRearLeft}, std::pair{kFrontRight, kRearRight}}) {
      const int a = link_of_wheel_[front], b = link_of_wheel_[rear];
      auto chain = std::make_unique<btMultiBodyGearConstraint>(
          body_.get(), a, body_.get(), b, btVector3(0, 0, 0), btVector3(0, 0, 0),
          btMatrix3x3::getIdentity(), btMatrix3x3::getIdentity());
      chain->setGearRatio(-1);
      chain->setMaxAppliedImpulse(BT_LARGE_FLOAT);
      world_->addMultiBodyConstraint(chain.get());
      chains_.push_back(std::move(chain));
    }
  btAlignedObjectArray<btQuaternion> scratch_q;
  btAlignedObjectArray<btVector3> scratch_m;
  body_->forwardKinematics(scratch_q, scratch_m);
  body_->updateCollisionObjectWorldTransforms(scratch_q, scratch_m);

  auto plane = std::make_unique<btStaticPlaneShape>(R_WF_.getColumn(2), 0);
  auto ground = std::make_unique<btCollisionObject>();
  ground->setCollisionShape(plane.get());
  ground->setFriction(1);  // neutral: the colliders carry their pairs (above)
  ground->setRollingFriction(0);
  ground->setSpinningFriction(0);
  ground->setContactProcessingThreshold(0);
  world_->addCollisionObject(ground.get(), btBroadphaseProxy::StaticFilter,
                             btBroadphaseProxy::AllFilter ^ btBroadphaseProxy::StaticFilter);
  shapes_.push_back(std::move(plane));
  objects_.push_back(std::move(ground));
}

BulletRobot::~BulletRobot() {
  for (auto& c : chains_) world_->removeMultiBodyConstraint(c.get());
  for (auto& o : objects_) world_->removeCollisionObject(o.get());
  world_->removeMultiBody(body_.get());
}

void BulletRobot::step(const std::array<double, kWheels>& tau) {
  for (int k = 0; k < kWheels; ++k) body_->addJointTorque(link_of_wheel_[k], tau[k]);
  solver_->clearRecords();
  world_->stepSimulation(dt_, 0, dt_);
}

double BulletRobot::wheelSpeed(int k) const { return body_->getJointVel(link_of_wheel_[k]); }

RigidState BulletRobot::base() const {
  return {body_->getBasePos(), body_->getBaseVel(), body_->getBaseOmega(),
          btMatrix3x3(body_->getWorldToBaseRot().inverse() * q_LC_.inverse())};
}

Pose2 BulletRobot::pose() const {
  const RigidState b = base();
  const btVector3 origin = R_WF_.transpose() * (b.com_W - b.R_WB * base_com_offset_L_);
  const btMatrix3x3 R_FB = R_WF_.transpose() * b.R_WB;
  return {origin.x(), origin.y(), std::atan2(R_FB[1][0], R_FB[0][0])};
}

namespace {
btVector3 originVelocity(const RigidState& b, const btVector3& com_offset_L) {
  return b.v_W + b.omega_W.cross(-(b.R_WB * com_offset_L));
}
}  // namespace

double BulletRobot::forwardSpeed() const {
  const RigidState b = base();
  return originVelocity(b, base_com_offset_L_).dot(b.R_WB.getColumn(0));
}

double BulletRobot::lateralSpeed() const {
  const RigidState b = base();
  return originVelocity(b, base_com_offset_L_).dot(b.R_WB.getColumn(1));
}

double BulletRobot::yawRate() const { return body_->getBaseOmega().dot(R_WF_.getColumn(2)); }

btVector3 BulletRobot::wheelCentre(int k) const {
  return body_->getLink(link_of_wheel_[k]).m_collider->getWorldTransform().getOrigin();
}

btVector3 BulletRobot::wheelAngularVelocity(int k) const {
  const btMultiBodyLinkCollider* c = body_->getLink(link_of_wheel_[k]).m_collider;
  return body_->getBaseOmega() + c->getWorldTransform().getBasis().getColumn(1) * wheelSpeed(k);
}

btVector3 BulletRobot::wheelPointVelocity(int k, const btVector3& r) const {
  const RigidState b = base();
  const btVector3 v_centre = b.v_W + b.omega_W.cross(wheelCentre(k) - b.com_W);
  return v_centre + wheelAngularVelocity(k).cross(r);
}

double BulletRobot::kineticEnergy() const {
  const RigidState b = base();
  auto rotational = [](const btMatrix3x3& R, const btVector3& I, const btVector3& w_W) {
    const btVector3 w = R.transpose() * w_W;  // in the body's principal frame
    return 0.5 * (I.x() * w.x() * w.x() + I.y() * w.y() * w.y() + I.z() * w.z() * w.z());
  };
  double E = 0.5 * base_mass_ * b.v_W.length2() +
             rotational(b.R_WB * btMatrix3x3(q_LC_), base_inertia_, b.omega_W);
  for (int i = 0; i < body_->getNumLinks(); ++i) {
    const btTransform& X = body_->getLink(i).m_collider->getWorldTransform();
    const btVector3 v = b.v_W + b.omega_W.cross(X.getOrigin() - b.com_W);
    const btVector3 w = i < kWheels ? wheelAngularVelocity(i) : b.omega_W;
    E += 0.5 * link_mass_[i] * v.length2() + rotational(X.getBasis(), link_inertia_[i], w);
  }
  return E;
}

double BulletRobot::potentialEnergy() const {
  double E = base_mass_ * g_ * body_->getBasePos().z();
  for (int i = 0; i < body_->getNumLinks(); ++i)
    E += link_mass_[i] * g_ * body_->getLink(i).m_collider->getWorldTransform().getOrigin().z();
  return E;
}

}  // namespace amr
