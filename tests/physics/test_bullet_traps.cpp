// Guards for the traps of Debian's Bullet 3.24 that the physics backend avoids.
#include <catch2/catch.hpp>
#include <cmath>

#include "maneuvers.h"
#include "physics/bullet_robot.h"
#include "physics/physics_backend.h"

using namespace amr;
using test::mean;

namespace {
// The base CoM sits on the axle midline, so each wheel carries a quarter; the rigid-contact trap
// split it 12/33/33/12 N (±50 %): anything beyond a few percent is the solver's.
constexpr double kEvenLoad = 0.03;
// Cruising torque = rolling + viscous within 2 %: the default link damping adds 23 %, cylinder
// wheels take 24 % off; 2 % is far inside both.
constexpr double kCruiseTorque = 0.02;
// Just above Bullet's default joint-speed clamp of 100 rad/s.
constexpr double kAboveDefaultClamp_rad_s = 105.0;
// A converged contact solve: halving the step moves the in-place yaw rate by under 0.1 % and the
// torque by under 1 % (cylinder wheels made the yaw rate itself depend on the step).
constexpr double kStepConvergedYaw = 1e-3;
constexpr double kStepConvergedTorque = 0.01;
}  // namespace

TEST_CASE(
    "soft contacts: the four wheels share the load evenly (rigid contact split it diagonally)") {
  RunConfig c = test::defaultRun();
  c.profile = test::straight(0.3, 0.5, 1.0);
  const BackendResult r = runPhysics(c);
  const double quarter = c.robot.mass_kg * c.world.gravity_m_s2 / 4;
  // The base CoM sits on the axle midline: any split beyond a few percent is the solver's.
  for (const auto& w : r.wheel_contact)
    CHECK(w.mean_normal_force_N == Approx(quarter).epsilon(kEvenLoad));
}

TEST_CASE("no hidden damping, sphere wheels: cruising costs exactly rolling resistance and drag") {
  RunConfig c = test::defaultRun();
  c.profile = test::straight(0.3, 0.5, 1.0);
  const BackendResult r = runPhysics(c);
  // Bullet's default 0.04 link damping would add ~23 % to this torque; cylinder wheels under-apply
  // the rolling friction (measured: 0.0141 instead of 0.0186 N·m, -24 %). Within 2 % of rolling +
  // viscous, neither trap is present.
  const AnalyticParams a = lumpedAnalytic(c, c.variant);
  const double expected = (a.mu_r * a.m_kg * a.g_m_s2 + a.mu_v * 0.3) * a.R_m / 4;
  CHECK(mean(r, 0.8, 1.5, [](const LogRow& x) { return x.torque_Nm[0]; }) ==
        Approx(expected).epsilon(kCruiseTorque));
}

TEST_CASE("joint speeds above Bullet's default 100 rad/s clamp are reachable") {
  const RunConfig c = test::defaultRun();
  BulletRobot robot(c.robot, c.floor, c.physics, 9.81, 1e-3, {0, 0, 0}, c.motor.rotor_inertia_kgm2);
  // 2 N·m a wheel, far above the friction limit μ·N·R ≈ 0.59 N·m: the wheels spin up while
  // slipping, past 100 rad/s within a second unless Bullet clamps them.
  for (int s = 0; s < 1000; ++s) robot.step({2.0, 2.0, 2.0, 2.0});
  for (int k = 0; k < kWheels; ++k) CHECK(robot.wheelSpeed(k) > kAboveDefaultClamp_rad_s);
}

TEST_CASE("the in-place turn has converged in the time step: 1 ms and 0.5 ms agree") {
  RunConfig coarse = test::defaultRun(), fine = coarse;
  fine.dt_s = 0.5e-3;
  coarse.profile = fine.profile = test::turnInPlace(2.0, 6.0, 2.0);
  const BackendResult a = runPhysics(coarse), b = runPhysics(fine);
  auto yaw = [](const BackendResult& r) {
    return mean(r, 0.8, 2.2, [](const LogRow& x) { return x.w_rad_s; });
  };
  auto torque = [](const BackendResult& r) {
    return mean(r, 0.8, 2.2, [](const LogRow& x) { return x.torque_Nm[kFrontRight]; });
  };
  CHECK(yaw(b) == Approx(yaw(a)).epsilon(kStepConvergedYaw));
  CHECK(torque(b) == Approx(torque(a)).epsilon(kStepConvergedTorque));
}
