// Contact physics against the lumped model on scripted manoeuvres. Each tolerance is named with
// the physical reason for its size; the measured agreement is usually far tighter.
#include <catch2/catch.hpp>
#include <cmath>

#include "maneuvers.h"
#include "physics/physics_backend.h"
#include "run/run_scenario.h"
#include "sim/analytic_backend.h"
#include "sim/analytic_plant.h"

using namespace amr;
using test::mean;

namespace {
// Straight line: rolling friction is a torque c·N per wheel, summed c·ΣN = c·m·g exactly; what is
// left is the soft contacts' dynamic deflection and the solver's convergence at 20 iterations.
constexpr double kStraightTorque = 0.02;
// Acceleration: the total force does not depend on the front/rear load transfer; the motor
// current lags the ramp by La/Ra and the PI corrects within ~30 ms of each ramp change.
constexpr double kRampTorque = 0.03;
// In place, pyramid: the skid moment μ·N·a per wheel with aligned pyramid friction is exact; the
// residue is the yaw-rate loop's settling and the front/rear normal-force split (CoM on the axle
// midline).
constexpr double kInPlaceTorque = 0.02;
// Arc: the centripetal force m·v·ω is carried by the same friction, shifting sliding between the
// axles and load between the sides, which the lumped model ignores; its share of the friction
// budget is of order v·ω/(μs·g) = 2 % at v = 0.1 m/s, r = 0.1 m.
constexpr double kArcTurningTorque = 0.04;
// ... and it turns the wheels' slip pattern, so the yaw rate at the model's wheel speeds differs
// by a share of the same order.
constexpr double kArcYawRate = 0.02;
// Squares: the extended model's charge against contact physics, the design target.
constexpr double kSquareCharge = 0.05;
// Steady speed and yaw rate against the command: the PI's integral removes the steady error, and
// what is left over the averaging window is the contacts' settling, far below 0.1 %.
constexpr double kSteadySpeed = 1e-3;
// Contact physics measures every ledger term; 2 % of the energy drawn is the design bound on what
// the ledger leaves unexplained, 1e-3 is what it achieves.
constexpr double kLedgerResidualFraction = 0.02;

double wheelTorque(const BackendResult& r, double t0, double t1, int k) {
  return mean(r, t0, t1, [k](const LogRow& x) { return x.torque_Nm[k]; });
}
}  // namespace

TEST_CASE("straight line at constant speed: wheel torque = (μr·m·g + μv·v)·R/4") {
  RunConfig c = test::defaultRun();
  c.profile = test::straight(0.3, 0.5, 4.0);
  const BackendResult r = runPhysics(c);
  const AnalyticParams& a = c.analytic;
  const double expected = (a.mu_r * a.m_kg * a.g_m_s2 + a.mu_v * 0.3) * a.R_m / 4;  // 0.01856 N·m
  for (int k = 0; k < kWheels; ++k)
    CHECK(wheelTorque(r, 1.5, 4.0, k) == Approx(expected).epsilon(kStraightTorque));
  CHECK(mean(r, 1.5, 4.0, [](const LogRow& x) { return x.v_m_s; }) ==
        Approx(0.3).epsilon(kSteadySpeed));
}

TEST_CASE("acceleration ramp: wheel torque = (m_eff·a + μr·m·g + μv·v)·R/4, inertias included") {
  RunConfig c = test::defaultRun();
  c.profile = test::straight(0.3, 0.5, 1.0);
  c.analytic.variant = Variant::Extended;
  const BackendResult phys = runPhysics(c), model = runAnalytic(c);
  for (int k = 0; k < kWheels; ++k)  // inside the 0.6 s ramp, away from its ends
    CHECK(wheelTorque(phys, 0.1, 0.5, k) ==
          Approx(wheelTorque(model, 0.1, 0.5, k)).epsilon(kRampTorque));
}

TEST_CASE(
    "pyramid, turn in place: per-wheel torque = μ·N·R·a/b + μr·N·R + viscous, at any heading") {
  RunConfig c = test::defaultRun();
  setContactLaw(c, ContactLaw::Pyramid);  // a pyramid fact: the circle's is in test_contact_law
  c.profile = test::turnInPlace(2.0, 6.0, 3.0);
  const AnalyticParams& a = c.analytic;
  const double N = a.m_kg * a.g_m_s2 / 4, b = a.L_m / 2;
  const double expected = a.mu_s * N * a.R_m * a.a_m / b + a.mu_r * N * a.R_m +
                          0.25 * a.mu_v * a.R_m * a.R_m * (2.0 * b / a.R_m);  // 0.4389 N·m
  for (double heading : {0.0, 0.5, 1.2}) {  // world-fixed friction axes would make this differ
    c.start = {0, 0, heading};
    const BackendResult r = runPhysics(c);
    INFO("heading " << heading);
    CHECK(mean(r, 1.0, 3.0, [](const LogRow& x) { return x.w_rad_s; }) ==
          Approx(2.0).epsilon(kSteadySpeed));
    for (int k = 0; k < kWheels; ++k)
      CHECK(std::abs(wheelTorque(r, 1.0, 3.0, k)) == Approx(expected).epsilon(kInPlaceTorque));
  }
}

TEST_CASE(
    "constant-radius arcs from 0.1 to 5 m: turning torque, yaw rate and wheel power follow the "
    "extended model") {
  for (double radius : {0.1, 0.3, 1.0, 5.0}) {
    RunConfig c = test::defaultRun();
    c.profile = test::arc(0.1, radius, 0.5, 4.0, 4.0);
    c.analytic.variant = Variant::Extended;
    const BackendResult phys = runPhysics(c), model = runAnalytic(c);
    auto turning = [](const BackendResult& r) {
      return wheelTorque(r, 1.5, 4.0, kFrontRight) + wheelTorque(r, 1.5, 4.0, kRearRight) -
             wheelTorque(r, 1.5, 4.0, kFrontLeft) - wheelTorque(r, 1.5, 4.0, kRearLeft);
    };
    auto power = [](const BackendResult& r) {
      return mean(r, 1.5, 4.0, [](const LogRow& x) {
        double p = 0;
        for (int k = 0; k < kWheels; ++k) p += x.torque_Nm[k] * x.wheel_speed_rad_s[k];
        return p;
      });
    };
    INFO("radius " << radius);
    CHECK(turning(phys) == Approx(turning(model)).epsilon(kArcTurningTorque));
    CHECK(power(phys) == Approx(power(model)).epsilon(kArcTurningTorque));
    CHECK(mean(phys, 1.5, 4.0, [](const LogRow& x) { return x.w_rad_s; }) ==
          Approx(0.1 / radius).epsilon(kArcYawRate));
  }
}

TEST_CASE("the 1 m squares: extended charge within 5 % of physics, ledger measured and closing") {
  for (const char* file : {"square_sharp_corners", "square_rounded_corners"}) {
    const Scenario sc = loadScenario(std::string(AMRTWIN_SOURCE_DIR "/worlds/") + file + ".yaml");
    RunOptions opt;
    opt.physics_tracked = false;
    const ScenarioRun run = runScenario(sc, opt);
    REQUIRE(run.results.size() == 3);
    const BackendResult &paper = run.results[0], &ext = run.results[1], &phys = run.results[2];
    INFO(file);
    CHECK(phys.charge_Ah == Approx(ext.charge_Ah).epsilon(kSquareCharge));
    CHECK(std::abs(phys.ledger.residualFraction()) < kLedgerResidualFraction);
    CHECK(phys.ledger.sliding_friction_J > 0);
    CHECK(phys.ledger.rolling_resistance_J > 0);
    WARN(file << ": paper variant charge " << paper.charge_Ah << " Ah vs physics " << phys.charge_Ah
              << " Ah (" << 100 * (paper.charge_Ah / phys.charge_Ah - 1) << " %)");
  }
}

namespace {
// A known limit of the extended model: it loads the four wheels alike (N = m·g/4) and turns the
// robot about its base origin, whatever the CoM. With the CoM x_c ahead of the axle midline the
// floor carries N = (m·g/4)(1 ± x_c/a) front and rear; the lighter rear wheels slide further, so
// the robot pivots near the loaded axle and the skid costs less than the model's moment.
//
// [N] The run's wheel normal forces against the static split (1 ± x_c/a)·m·g/4: the turn's
// centripetal force on the CoM, m·ω²·(x_pivot − x_c) ≤ 8 kg·(2.4 rad/s)²·0.07 m = 3.2 N, at the
// CoM's height (~0.08 m) over the 0.2 m wheelbase moves up to 0.65 N a wheel from the front axle
// to the rear one (measured 0.44-0.59 N).
constexpr double kLoadTransfer_N = 1.0;
// [m] The pivot from 10 ms pose differences, on sphere contacts whose points roll over the
// spheres as the chassis tilts on its springs: 5 mm of a 100 mm half-wheelbase.
constexpr double kPivotEstimate_m = 0.005;

// The default run with the root link's CoM (its inertial origin) moved forward by dx [m].
RunConfig withBaseComAhead(double dx) {
  RunConfig c = test::defaultRun();
  RobotDescription d = c.robot.description;
  for (LinkDesc& l : d.links)
    if (l.name == d.root_link) l.inertial_origin.p.x() += dx;
  setRobot(c, buildRobotModel(d));
  c.analytic.variant = Variant::Extended;
  return c;
}

// The pivot's distance ahead of the base origin [m], −v_y/ω of the origin in the body frame, from
// the logged poses over [t0, t1].
double pivotAhead(const BackendResult& r, double t0, double t1) {
  double s = 0;
  int n = 0;
  for (size_t i = 1; i < r.log.size(); ++i) {
    const LogRow &p = r.log[i - 1], &q = r.log[i];
    if (p.t_s < t0 || q.t_s > t1) continue;
    const double th = 0.5 * (p.pose.theta_rad + q.pose.theta_rad);
    const double vy =
        (-std::sin(th) * (q.pose.x_m - p.pose.x_m) + std::cos(th) * (q.pose.y_m - p.pose.y_m)) /
        (q.t_s - p.t_s);
    s += -vy / (0.5 * (p.w_rad_s + q.w_rad_s));
    ++n;
  }
  return n ? s / n : 0.0;
}

// The sliding friction work per radian turned [N·m]: the skid moment the run paid.
double slidingMoment(const BackendResult& r) {
  double angle = 0;
  for (size_t i = 1; i < r.log.size(); ++i)
    angle +=
        0.5 * std::abs(r.log[i].w_rad_s + r.log[i - 1].w_rad_s) * (r.log[i].t_s - r.log[i - 1].t_s);
  return r.ledger.sliding_friction_J / angle;
}
}  // namespace

TEST_CASE(
    "CoM ahead of the axle midline, in place: physics loads the front axle and pivots near it, "
    "skidding for less than the extended model's equal-load moment (a known limit)") {
  RunConfig c0 = withBaseComAhead(0.0);
  c0.profile = test::turnInPlace(2.0, 6.0, 3.0);
  const double centred = slidingMoment(runPhysics(c0));  // the default robot: the model's ±0.2 %
  for (double dx : {0.02, 0.04}) {
    RunConfig c = withBaseComAhead(dx);
    c.profile = c0.profile;
    const BackendResult phys = runPhysics(c), model = runAnalytic(c);
    const AnalyticParams& a = c.analytic;
    const double xc = c.robot.com_B_m.x(), N = a.m_kg * a.g_m_s2 / 4;
    const double pivot = pivotAhead(phys, 1.0, 3.0);
    const double w = mean(phys, 1.0, 3.0, [](const LogRow& x) { return x.w_rad_s; });
    INFO("root CoM +" << dx << " m, robot CoM " << xc << " m: physics pivot " << pivot
                      << " m, yaw rate " << w << " rad/s, skid moment " << slidingMoment(phys)
                      << " N·m (model " << slidingMoment(model) << "), energy " << phys.energy_Wh
                      << " Wh (model " << model.energy_Wh << ")");
    for (int k = 0; k < kWheels; ++k) {
      const bool front = k == kFrontLeft || k == kFrontRight;
      CHECK(phys.wheel_contact[k].mean_normal_force_N ==
            Approx(N * (1 + (front ? xc : -xc) / a.a_m)).margin(kLoadTransfer_N));
    }
    // It turns neither about its CoM nor about its base origin (the model's pivot) but between
    // the CoM and the loaded front axle.
    CHECK(pivot > xc + kPivotEstimate_m);
    CHECK(pivot < a.a_m + kPivotEstimate_m);
    // The model's moment does not see the offset; the physics' falls with it, by more than the
    // in-place agreement of the centred robot.
    CHECK(slidingMoment(model) ==
          Approx(coefficients(c0.analytic).M_slide_Nm).epsilon(kInPlaceTorque));
    CHECK(slidingMoment(phys) < (1 - kInPlaceTorque) * centred);
    // The side speeds the model asks for turn the robot faster than commanded.
    CHECK(w > 2.0 * (1 + kArcYawRate));
    WARN("known limit, CoM " << xc << " m ahead: pivot " << pivot << " m, yaw " << w
                             << " rad/s of 2, skid moment " << slidingMoment(phys)
                             << " N·m against the "
                             << "model's " << slidingMoment(model) << " N·m");
  }
}

TEST_CASE(
    "CoM ahead of the axle midline, on a 1 m arc: the extended model's equal loads overstate the "
    "turning torque (a known limit)") {
  for (double dx : {0.02, 0.04}) {
    RunConfig c = withBaseComAhead(dx);
    c.profile = test::arc(0.1, 1.0, 0.5, 4.0, 4.0);
    const BackendResult phys = runPhysics(c), model = runAnalytic(c);
    auto turning = [](const BackendResult& r) {
      return wheelTorque(r, 1.5, 4.0, kFrontRight) + wheelTorque(r, 1.5, 4.0, kRearRight) -
             wheelTorque(r, 1.5, 4.0, kFrontLeft) - wheelTorque(r, 1.5, 4.0, kRearLeft);
    };
    INFO("root CoM +" << dx << " m: turning torque " << turning(phys) << " N·m (model "
                      << turning(model) << "), yaw rate "
                      << mean(phys, 1.5, 4.0, [](const LogRow& x) { return x.w_rad_s; })
                      << " rad/s of 0.1, energy " << phys.energy_Wh << " Wh (model "
                      << model.energy_Wh << ")");
    // The centred robot agrees within kArcTurningTorque (above); the offset one does not.
    CHECK(turning(phys) < (1 - kArcTurningTorque) * turning(model));
    WARN("known limit, 1 m arc, root CoM +" << dx << " m: turning torque " << turning(phys)
                                            << " N·m against the model's " << turning(model));
  }
}

TEST_CASE(
    "CoM 32 mm ahead, open loop at ±0.3 N·m a wheel: physics turns in place, the extended model "
    "holds (a known limit)") {
  const RunConfig c = withBaseComAhead(0.04);
  const std::array<double, kWheels> turn{-0.3, -0.3, 0.3, 0.3};  // [N·m] left back, right ahead
  // The model's drive moment (L_eff/2R)·(τr − τl) = 4.23 N·m is below its sliding moment
  // μs·m·g·a·√(a² + b²)/b = 4.82 N·m whatever the CoM: it never breaks away.
  const AnalyticCoeffs k = coefficients(c.analytic);
  REQUIRE(k.L_m / (2 * k.R_m) * (2 * turn[kFrontRight] - 2 * turn[kFrontLeft]) < k.M_slide_Nm);
  // [rad/s] Turning: well above the rate a creeping breakaway would leave after 2 s.
  constexpr double kTurning_rad_s = 1.0;
  for (const bool bullet : {false, true}) {
    INFO((bullet ? "Bullet" : "analytic") << " plant");
    const std::unique_ptr<Plant> p =
        bullet ? makeBulletPlant(c) : std::unique_ptr<Plant>(std::make_unique<AnalyticPlant>(c));
    for (int s = 0; s < 300; ++s) p->step({0, 0, 0, 0});  // settle on the contact springs
    for (int s = 0; s < 2000; ++s) p->step(turn);
    CHECK((std::abs(p->twist().w_rad_s) > kTurning_rad_s) == bullet);
    WARN((bullet ? "Bullet" : "analytic")
         << " plant after 2 s at ±0.3 N·m: " << p->twist().w_rad_s << " rad/s");
  }
}
