// The friction pair of a link and the floor (model/floor_contact.h) is what Bullet's contacts
// carry: the adapter hands Bullet each pair, whatever Bullet's own combination rule, for the
// wheels (whose pair the analytic model lumps into μ_s and μ_r) and for a chassis link with its
// own <contact>. Each case is measured against floorContact() itself, so it holds for any rule.
#include <catch2/catch.hpp>
#include <cmath>

#include "maneuvers.h"
#include "model/floor_contact.h"
#include "physics/bullet_robot.h"

using namespace amr;

namespace {
// [-] A sliding wheel's friction is its pair's μ·N: the circle law projects onto the bound, so
// the worst wheel sits on it to rounding; a rule other than the pair's is off by its ratio.
constexpr double kOnTheBound = 1e-6;
// [m/s] A wheel patch sliding faster than this is past the stick–slip transition.
constexpr double kSliding_m_s = 1e-2;
// [-] The μ a chassis sliding down the grade shows, g(sin θ − μ cos θ) = its acceleration: its
// pair's to 1 % (measured +0.2 % and +0.6 % for pairs of 0.25 and 0.6: Bullet's box contact points
// are found afresh a few mm apart as it slides); the chassis's or the floor's μ alone is 100 % off.
constexpr double kSlidingMu = 0.01;
// [m] A chassis held by static friction creeps on its soft contacts by far less than 1 mm.
constexpr double kHeld_m = 1e-3;
constexpr double kDt_s = 1e-3;
constexpr double kG_m_s2 = 9.81;

FloorParams floorWith(double mu, double grade_rad = 0) {
  FloorParams f;
  f.lateral_friction = mu;
  f.grade_rad = grade_rad;
  return f;
}
}  // namespace

TEST_CASE("Bullet's sliding wheels push with their pair's μ, not the wheel's or the floor's") {
  const RunConfig c = test::defaultRun();
  const FloorParams floor = floorWith(0.6);  // the wheels' 0.5: a pair unlike either
  const double mu = floorContact(c.robot.wheel_contact, floor).friction;
  REQUIRE(mu != c.robot.wheel_contact.lateral_friction);
  REQUIRE(mu != floor.lateral_friction);
  BulletRobot robot(c.robot, floor, c.physics, kG_m_s2, kDt_s, {0, 0, 0},
                    c.motor.rotor_inertia_kgm2);
  for (int s = 0; s < 300; ++s) robot.step({0, 0, 0, 0});
  double worst = 0;
  for (int s = 0; s < 1000; ++s) {  // far beyond the grip: every wheel slides, spinning the robot
    robot.step({-1.0, -1.0, 1.0, 1.0});
    for (const WheelContactRecord& r : robot.contacts()) {
      const btVector3 v = robot.wheelPointVelocity(r.wheel, r.lever_arm);
      if (std::hypot(v.dot(r.dir_rolling), v.dot(r.dir_axle)) < kSliding_m_s) continue;
      const double f = std::hypot(r.rolling_impulse_N_s, r.lateral_impulse_N_s);
      worst = std::max(worst, f / (mu * r.normal_impulse_N_s));
    }
  }
  CHECK(worst == Approx(1.0).margin(kOnTheBound));
}

TEST_CASE("a chassis on its own <contact> slides down a grade exactly when its pair's μ < tan θ") {
  RunConfig c = test::defaultRun();
  RobotDescription d = c.robot.description;
  LinkDesc& base = *std::find_if(d.links.begin(), d.links.end(),
                                 [&](const LinkDesc& l) { return l.name == d.root_link; });
  // The chassis box lowered to 2 mm below the wheels' bottoms: it carries the whole robot.
  const double axle_z = d.joints.front().origin.p.z(), R = c.robot.wheel_radius_m;
  REQUIRE(base.collisions.size() == 1);
  Shape& box = base.collisions.front();
  box.origin.p.z() = axle_z - R - 0.002 + 0.5 * box.box_size_m.z();
  base.has_contact = true;
  const double floor_mu = 0.5;
  for (double chassis_mu : {0.5, 1.2}) {
    base.contact.lateral_friction = chassis_mu;
    const RobotModel m = buildRobotModel(d);
    const double mu = floorContact(base.contact, floorWith(floor_mu)).friction;
    for (double ratio : {0.85, 1.15}) {  // tan θ against the pair's μ
      const double grade = std::atan(ratio * mu);
      BulletRobot robot(m, floorWith(floor_mu, grade), c.physics, kG_m_s2, kDt_s, {0, 0, 0},
                        c.motor.rotor_inertia_kgm2);
      for (int s = 0; s < 300; ++s) robot.step({0, 0, 0, 0});
      const Pose2 from = robot.pose();
      const double v_from = robot.base().v_W.length();
      constexpr int kSteps = 1000;
      for (int s = 0; s < kSteps; ++s) robot.step({0, 0, 0, 0});
      INFO("chassis μ " << chassis_mu << ", pair μ " << mu << ", tan θ " << std::tan(grade));
      if (ratio < 1) {
        CHECK(std::hypot(robot.pose().x_m - from.x_m, robot.pose().y_m - from.y_m) < kHeld_m);
      } else {  // Coulomb's slide a = g(sin θ − μ cos θ), read back as the μ that gives a
        const double a = (robot.base().v_W.length() - v_from) / (kSteps * kDt_s);
        const double mu_sliding = (std::sin(grade) - a / kG_m_s2) / std::cos(grade);
        CHECK(mu_sliding == Approx(mu).epsilon(kSlidingMu));
      }
    }
  }
}
