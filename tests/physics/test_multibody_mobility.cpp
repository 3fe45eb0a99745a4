// The robot's mobility M⁻¹ kept for a step (physics/multibody_mobility.h) against Bullet's own
// articulated-body pass, calcAccelerationDeltasMultiDof, at poses and wheel angles that differ
// from the one it was measured at.
#include <BulletDynamics/Featherstone/btMultiBody.h>

#include <catch2/catch.hpp>
#include <cmath>
#include <memory>
#include <random>
#include <vector>

#include "physics/multibody_mobility.h"

using namespace amr;

namespace {
// M⁻¹·f from the kept matrix and from the articulated-body pass differ by rounding only: both are
// the same linear map, one of them rotated twice (~10 operations of 1e-16 each).
constexpr double kRounding = 1e-12;

// The default robot's structure (urdf/amr_skid4.urdf): a 6.4 kg box on four 0.4 kg wheels
// turning about their link's y axis, with the given wheel inertia [kg·m²] and CoM offset along
// the link's x from the axle [m].
std::unique_ptr<btMultiBody> robot(const btVector3& wheel_inertia, double com_off_axis_m = 0) {
  auto body =
      std::make_unique<btMultiBody>(4, 6.4, btVector3(0.0267, 0.0745, 0.0905), false, false);
  const double x[4] = {0.1, -0.1, 0.1, -0.1}, y[4] = {0.14, 0.14, -0.14, -0.14};
  for (int k = 0; k < 4; ++k)
    body->setupRevolute(k, 0.4, wheel_inertia, -1, btQuaternion::getIdentity(), btVector3(0, 1, 0),
                        btVector3(x[k], y[k], -0.03), btVector3(com_off_axis_m, 0, 0), true);
  body->finalizeMultiDof();
  return body;
}

// Places the body (pose, wheel angles, velocities), runs Bullet's forward dynamics of a step
// (which caches what calcAccelerationDeltasMultiDof reads), and returns the largest difference
// of M⁻¹·f between the mobility and Bullet over random f, relative to the largest entry.
double mismatch(btMultiBody& body, MultiBodyMobility& mobility, std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-1, 1);
  body.setBasePos(btVector3(u(rng), u(rng), 0.06));
  body.setWorldToBaseRot(btQuaternion(btVector3(u(rng), u(rng), 1).normalized(), 3 * u(rng)));
  body.setBaseOmega(btVector3(u(rng), u(rng), u(rng)));
  body.setBaseVel(btVector3(u(rng), u(rng), u(rng)));
  for (int k = 0; k < 4; ++k) {
    body.setJointPos(k, 3 * u(rng));
    body.setJointVel(k, 10 * u(rng));
  }
  btAlignedObjectArray<btScalar> r;
  btAlignedObjectArray<btVector3> v;
  btAlignedObjectArray<btMatrix3x3> m;
  body.computeAccelerationsArticulatedBodyAlgorithmMultiDof(0, r, v, m, false, false, false);
  mobility.update(body);
  const int n = 6 + body.getNumDofs();
  double worst = 0;
  for (int trial = 0; trial < 20; ++trial) {
    std::vector<btScalar> f(n), bullet(n), kept(n);
    for (double& x : f) x = u(rng);
    body.calcAccelerationDeltasMultiDof(f.data(), bullet.data(), r, v);
    mobility.apply(f.data(), kept.data());
    double scale = 0, diff = 0;
    for (int i = 0; i < n; ++i) {
      scale = std::max(scale, std::abs(bullet[i]));
      diff = std::max(diff, std::abs(kept[i] - bullet[i]));
    }
    worst = std::max(worst, diff / scale);
  }
  return worst;
}
}  // namespace

TEST_CASE("mobility: round wheels keep M⁻¹ in the base's axes, at any pose and wheel angle") {
  auto body = robot(btVector3(0.000413333, 0.00072, 0.000413333));
  MultiBodyMobility mobility(*body);
  CHECK(mobility.constantInBaseAxes());
  std::mt19937 rng(1);
  for (int pose = 0; pose < 5; ++pose) CHECK(mismatch(*body, mobility, rng) < kRounding);
}

TEST_CASE("mobility: wheels whose mass turns with them are measured again every step") {
  std::mt19937 rng(2);
  SECTION("an inertia not symmetric about the axle") {
    auto body = robot(btVector3(0.0002, 0.00072, 0.0006));
    MultiBodyMobility mobility(*body);
    CHECK_FALSE(mobility.constantInBaseAxes());
    for (int pose = 0; pose < 5; ++pose) CHECK(mismatch(*body, mobility, rng) < kRounding);
  }
  SECTION("a CoM off the axle") {
    auto body = robot(btVector3(0.000413333, 0.00072, 0.000413333), 0.01);
    MultiBodyMobility mobility(*body);
    CHECK_FALSE(mobility.constantInBaseAxes());
    for (int pose = 0; pose < 5; ++pose) CHECK(mismatch(*body, mobility, rng) < kRounding);
  }
}

TEST_CASE("mobility: a wheel row's Jacobian is Bullet's (fillConstraintJacobianMultiDof)") {
  auto body = robot(btVector3(0.000413333, 0.00072, 0.000413333), 0.01);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1, 1);
  btAlignedObjectArray<btScalar> r;
  btAlignedObjectArray<btVector3> v;
  btAlignedObjectArray<btMatrix3x3> m;
  btAlignedObjectArray<btQuaternion> q;
  btAlignedObjectArray<btVector3> o;
  const int n = 6 + body->getNumDofs();
  for (int pose = 0; pose < 5; ++pose) {
    body->setBasePos(btVector3(u(rng), u(rng), 0.06));
    body->setWorldToBaseRot(btQuaternion(btVector3(u(rng), u(rng), 1).normalized(), 3 * u(rng)));
    for (int k = 0; k < 4; ++k) body->setJointPos(k, 3 * u(rng));
    body->forwardKinematics(q, o);  // the link transforms of the step, as Bullet's world does
    for (int link = -1; link < 4; ++link) {
      const btVector3 p(u(rng), u(rng), u(rng)), n_lin(u(rng), u(rng), u(rng)),
          n_ang(u(rng), u(rng), u(rng));
      std::vector<btScalar> bullet(n), ours(n);
      body->fillConstraintJacobianMultiDof(link, p, n_ang, n_lin, bullet.data(), r, v, m);
      MultiBodyMobility::jacobian(*body, link, p, n_lin, n_ang, ours.data());
      for (int i = 0; i < n; ++i) CHECK(std::abs(ours[i] - bullet[i]) < kRounding);
    }
  }
}
