// Contact physics against the lumped model on scripted manoeuvres. Each tolerance is named with
// the physical reason for its size; the measured agreement is usually far tighter.
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <sstream>

#include "analytic/skid_solution.h"
#include "common/angles.h"
#include "loop/analytic_backend.h"
#include "loop/analytic_plant.h"
#include "maneuvers.h"
#include "physics/physics_backend.h"
#include "run/run_scenario.h"
#include "run/skidpad.h"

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
  const AnalyticParams a = lumpedAnalytic(c, c.variant);
  const double expected = (a.mu_r * a.m_kg * a.g_m_s2 + a.mu_v * 0.3) * a.R_m / 4;  // 0.01856 N·m
  for (int k = 0; k < kWheels; ++k)
    CHECK(wheelTorque(r, 1.5, 4.0, k) == Approx(expected).epsilon(kStraightTorque));
  CHECK(mean(r, 1.5, 4.0, [](const LogRow& x) { return x.v_m_s; }) ==
        Approx(0.3).epsilon(kSteadySpeed));
}

TEST_CASE("acceleration ramp: wheel torque = (m_eff·a + μr·m·g + μv·v)·R/4, inertias included") {
  RunConfig c = test::defaultRun();
  c.profile = test::straight(0.3, 0.5, 1.0);
  c.variant = Variant::Extended;
  const BackendResult phys = runPhysics(c), model = runAnalytic(c);
  for (int k = 0; k < kWheels; ++k)  // inside the 0.6 s ramp, away from its ends
    CHECK(wheelTorque(phys, 0.1, 0.5, k) ==
          Approx(wheelTorque(model, 0.1, 0.5, k)).epsilon(kRampTorque));
}

TEST_CASE(
    "pyramid, turn in place: per-wheel torque = μ·N·R·a/b + μr·N·R + viscous, at any heading") {
  RunConfig c = test::defaultRun();
  c.physics.contact_law =
      ContactLaw::Pyramid;  // a pyramid fact: the circle's is in test_contact_law
  c.profile = test::turnInPlace(2.0, 6.0, 3.0);
  const AnalyticParams a = lumpedAnalytic(c, c.variant);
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
    c.variant = Variant::Extended;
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

namespace {
// [rad] The heading through one of the smooth route's corners against the command. What the model
// leaves: where the inner wheels cross zero speed their motors' friction flips sign and the side's
// PI lags the target by 3-14 mm/s for ~0.2 s on a 0.42 m track, and the feed-forward's lumped
// torques ramp away from the wheels' (the integral trails a ramp): measured 0.2-0.25 deg of 90.
// Twice that is the bound. With the lateral velocity quasi-static (the chassis' side slip
// following the turn at once, ΣF_y = m·v·ω) the targets' front-rear spread was 0.087 m/s against
// physics' 0.053 and the robot under-turned each corner by 1.2 deg.
constexpr double kCornerHeading_rad = 0.5 * kPi / 180;  // 0.5 deg
}  // namespace

TEST_CASE(
    "a smooth corner (clothoid up and down at 4 rad/s^2, v = 0.3 m/s, peak 2.5 rad/s), a motor a "
    "wheel, open loop: physics turns through the commanded angle") {
  RunConfig c = loadScenario(AMRTWIN_SOURCE_DIR "/worlds/route_smooth_turns.yaml").run;
  REQUIRE(c.drive == DriveTopology::PerWheel);
  REQUIRE(c.use_feedforward);
  constexpr double alpha = 4.0, w_peak = 2.5;
  c.profile = test::smoothCorner(0.3, 0.3, alpha, w_peak);
  c.pose_tracking = false;
  const BackendResult phys = runPhysics(c);
  const double commanded = w_peak * w_peak / alpha;  // the triangle's area: 1.5625 rad, 89.5 deg
  const double turned = phys.log.back().pose.theta_rad - phys.log.front().pose.theta_rad;
  INFO("turned " << turned * 180 / kPi << " deg of " << commanded * 180 / kPi);
  CHECK(std::abs(turned - commanded) < kCornerHeading_rad);
}

TEST_CASE(
    "the wheel-speed targets through that corner: solved at every step, the side slip a state that "
    "lags the turn and settles on the steady solution") {
  const RunConfig c = loadScenario(AMRTWIN_SOURCE_DIR "/worlds/route_smooth_turns.yaml").run;
  const AnalyticParams a = lumpedAnalytic(c, Variant::Extended);
  const SkidSolver solver(a, kSlipRegularisation_m_s);
  constexpr double v = 0.3, alpha = 4.0, w_peak = 2.5, w_arc = 1.0, dt = 1e-3;
  SideSlip slip;
  int unsolved = 0;
  double w = 0, peak_vy = 0, peak_vy_steady = 0;
  // Up and down the clothoid (one inner wheel's slip passes zero on each half: the pivot crosses
  // its contact), then a steady arc at w_arc.
  auto step = [&](double dw) {
    const SkidSolution s = solver.solve(v, w, 0, dw, 0, &slip, dt);
    unsolved += s.converged ? 0 : 1;
    slip = s.slip;
    peak_vy = std::max(peak_vy, std::abs(slip.v_lateral_m_s));
    peak_vy_steady = std::max(peak_vy_steady,
                              std::abs(solver.solve(v, w, 0, dw, 0, nullptr).slip.v_lateral_m_s));
  };
  for (; w < w_peak; w += alpha * dt) step(alpha);
  for (; w > 0; w -= alpha * dt) step(-alpha);
  CHECK(unsolved == 0);
  INFO("peak side slip " << peak_vy << " m/s, quasi-static " << peak_vy_steady);
  // Physics' chassis peaks at 0.128 m/s, the quasi-static solution at 0.138 m/s with a jump where
  // the yaw acceleration changes sign.
  CHECK(peak_vy < peak_vy_steady);
  w = w_arc;
  for (int k = 0; k < 3000; ++k) step(0);
  const SkidSolution steady = solver.solve(v, w_arc, 0, 0, 0, nullptr);
  // A first-order lag m/(∂ΣF_y/∂v_y), 0.14 s here (a wheel's lateral stiffness μN·s_x²/|s|³ is
  // small where its slip runs mostly along it): three seconds settle it to rounding.
  CHECK(slip.v_lateral_m_s == Approx(steady.slip.v_lateral_m_s).margin(1e-9));
  for (int k = 0; k < 4; ++k)
    CHECK(slip.u_wheel_m_s[k] == Approx(steady.slip.u_wheel_m_s[k]).margin(1e-9));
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
// The CoM off the axle midline: the floor carries N = (m·g/4)(1 ± c_x/a) front and rear, the light
// wheels slide further and the robot pivots near its loaded axle (analytic/skid_solution.h). The
// extended model against contact physics at CoM offsets up to ±0.4·a, on both drives.
//
// [-] Effective track, skid moment and turning torque: physics' soft contacts let the chassis
// pitch and roll on its springs (the load plane moves by the contacts' deflection), its sphere
// contacts roll over the spheres as it tilts (their points move by up to ~2 mm of a 100 mm
// half-wheelbase), and its wheel loops settle on a ripple; together about 1 % (measured on the
// centred robot: 0.2 %, offset ones up to 1.6 %), so 3 % is the bound, the design target of
// issue 22.
constexpr double kAxleLoads = 0.03;
// [m] The pivot from 10 ms pose differences, on sphere contacts whose points roll over the
// spheres as the chassis tilts on its springs: 5 mm of a 100 mm half-wheelbase.
constexpr double kPivotEstimate_m = 0.005;

// The default run with the robot's CoM moved forward to x_c [m] of the wheel-centre midpoint (the
// root link's inertial origin moved), its drive set first.
RunConfig withComAt(double x_c, DriveTopology drive) {
  RunConfig c = test::defaultRun();
  c.drive = drive;
  RobotDescription d = c.robot.description;
  const double m = c.robot.mass_kg, x0 = lumpedAnalytic(c, c.variant).com_x_m;
  for (LinkDesc& l : d.links)
    if (l.name == d.root_link) l.inertial_origin.p.x() += (x_c - x0) * m / l.mass_kg;
  c.robot = buildRobotModel(d);
  c.variant = Variant::Extended;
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

// The sliding friction work per radian turned [N·m] over the run: the skid moment it paid.
double slidingMoment(const BackendResult& r) {
  double angle = 0;
  for (size_t i = 1; i < r.log.size(); ++i)
    angle +=
        0.5 * std::abs(r.log[i].w_rad_s + r.log[i - 1].w_rad_s) * (r.log[i].t_s - r.log[i - 1].t_s);
  return r.ledger.sliding_friction_J / angle;
}

// The effective track (u_R − u_L)/ω [m] over [t0, t1], the sides' mean rim speeds.
double effectiveTrack(const BackendResult& r, double R, double t0, double t1) {
  return mean(r, t0, t1, [R](const LogRow& x) {
    const double* u = x.wheel_speed_rad_s.data();
    return 0.5 * R * (u[kFrontRight] + u[kRearRight] - u[kFrontLeft] - u[kRearLeft]) / x.w_rad_s;
  });
}

double turningTorque(const BackendResult& r, double t0, double t1) {
  return wheelTorque(r, t0, t1, kFrontRight) + wheelTorque(r, t0, t1, kRearRight) -
         wheelTorque(r, t0, t1, kFrontLeft) - wheelTorque(r, t0, t1, kRearLeft);
}
}  // namespace

TEST_CASE(
    "CoM off the axle midline, in place, both drives: the robot pivots near its loaded axle, "
    "effective track, skid moment and turning torque as the extended model says") {
  constexpr double kYaw = 1.0;  // [rad/s] the characterize in-place rate
  for (const DriveTopology drive : {DriveTopology::PerSide, DriveTopology::PerWheel})
    for (const double share : {-0.4, 0.4}) {
      RunConfig c = withComAt(share * test::defaultRun().robot.halfWheelbase(), drive);
      c.profile = test::turnInPlace(kYaw, 4.0, 2.0);  // steady over [0.75, 2.25] s
      const BackendResult phys = runPhysics(c), model = runAnalytic(c);
      const AnalyticParams a = lumpedAnalytic(c, c.variant);
      const AnalyticCoeffs k = coefficients(a);
      const double t0 = 0.75, t1 = 2.25;
      const double track = effectiveTrack(phys, a.R_m, t0, t1);
      const double w = mean(phys, t0, t1, [](const LogRow& x) { return x.w_rad_s; });
      const double pivot = pivotAhead(phys, t0, t1);
      std::ostringstream figures;
      figures << driveName(drive) << ", CoM " << a.com_x_m << " m: yaw rate " << w
              << " rad/s, track " << track << " m (model " << k.L_m << "), pivot " << pivot
              << " m (model " << k.icr_x_m << "), skid moment " << slidingMoment(phys)
              << " N·m (model " << slidingMoment(model) << "), turning torque "
              << turningTorque(phys, t0, t1) << " N·m (model " << turningTorque(model, t0, t1)
              << ")";
      INFO(figures.str());
      CHECK(w == Approx(kYaw).epsilon(kAxleLoads));
      CHECK(track == Approx(k.L_m).epsilon(kAxleLoads));
      CHECK(pivot == Approx(k.icr_x_m).margin(kPivotEstimate_m));
      CHECK(slidingMoment(phys) == Approx(slidingMoment(model)).epsilon(kAxleLoads));
      CHECK(turningTorque(phys, t0, t1) ==
            Approx(turningTorque(model, t0, t1)).epsilon(kAxleLoads));
      WARN(figures.str());
    }
}

TEST_CASE(
    "slip law (v_s = 0.1 m/s) in place at 0.5 and 2 rad/s, CoM centred and at -0.4 a, physics' "
    "track and turning torque as the model's at each rate") {
  // docs/contact_law.md: with equal loads the track is Coulomb's at every rate and the torque
  // grows as g(S/v_s); with the CoM behind the midline the track narrows with the rate.
  constexpr double kSlip_m_s = 0.1;
  for (const double share : {0.0, -0.4}) {
    double phys_track[2], model_track[2], phys_torque[2], model_torque[2];
    for (int i = 0; i < 2; ++i) {
      const double w = i == 0 ? 0.5 : 2.0;
      RunConfig c =
          withComAt(share * test::defaultRun().robot.halfWheelbase(), DriveTopology::PerSide);
      c.floor.slip_velocity_m_s = kSlip_m_s;
      c.profile = test::turnInPlace(w, 4.0, 2.0);  // steady over [0.5, 2.125] s at both rates
      const BackendResult phys = runPhysics(c);
      const AnalyticParams a = lumpedAnalytic(c, c.variant);
      const SkidSolver solver(a, kSlipRegularisation_m_s);
      const SkidSolution s = solver.solve(0, w, 0, 0, 0, nullptr);
      REQUIRE(s.converged);
      const double t0 = 1.0, t1 = 2.0;
      phys_track[i] = effectiveTrack(phys, a.R_m, t0, t1);
      model_track[i] = (s.slip.u_right_m_s - s.slip.u_left_m_s) / w;
      phys_torque[i] = turningTorque(phys, t0, t1);
      // The per-wheel solution's: a chained side logs its motor's torque at each of its wheels.
      auto side = [&](int front, int rear) {
        return a.R_m * (solver.axleForce(s, front) + solver.axleForce(s, rear));
      };
      model_torque[i] = 2 * (side(kFrontRight, kRearRight) - side(kFrontLeft, kRearLeft));
      const double yaw = mean(phys, t0, t1, [](const LogRow& x) { return x.w_rad_s; });
      std::ostringstream figures;
      figures << "CoM share " << share << ", " << w << " rad/s (physics " << yaw << "): track "
              << phys_track[i] << " m (model " << model_track[i] << "), turning torque "
              << phys_torque[i] << " N·m (model " << model_torque[i] << ")";
      INFO(figures.str());
      WARN(figures.str());
      CHECK(yaw == Approx(w).epsilon(kAxleLoads));
      CHECK(phys_track[i] == Approx(model_track[i]).epsilon(kAxleLoads));
      CHECK(phys_torque[i] == Approx(model_torque[i]).epsilon(kAxleLoads));
    }
    // The rate's effect, the same in both: the torque ratio (and with the CoM off, the track's).
    INFO("CoM share " << share << ": track ratio 0.5/2 rad/s " << phys_track[0] / phys_track[1]
                      << " (model " << model_track[0] / model_track[1] << "), torque ratio "
                      << phys_torque[0] / phys_torque[1] << " (model "
                      << model_torque[0] / model_torque[1] << ")");
    CHECK(phys_torque[0] / phys_torque[1] ==
          Approx(model_torque[0] / model_torque[1]).epsilon(kAxleLoads));
    CHECK(model_torque[0] / model_torque[1] < 1 - 3 * kAxleLoads);
    CHECK(phys_track[0] / phys_track[1] ==
          Approx(model_track[0] / model_track[1]).epsilon(kAxleLoads));
    if (share != 0) CHECK(model_track[0] / model_track[1] > 1 + 3 * kAxleLoads);
  }
}

TEST_CASE(
    "CoM off the axle midline, on a 1 m arc, both drives: turning torque and yaw rate as the "
    "extended model says") {
  for (const DriveTopology drive : {DriveTopology::PerSide, DriveTopology::PerWheel})
    for (const double share : {-0.4, 0.4}) {
      RunConfig c = withComAt(share * test::defaultRun().robot.halfWheelbase(), drive);
      c.profile = test::arc(0.1, 1.0, 0.5, 4.0, 3.0);
      const BackendResult phys = runPhysics(c), model = runAnalytic(c);
      const double t0 = 1.0, t1 = 3.0;
      const double w = mean(phys, t0, t1, [](const LogRow& x) { return x.w_rad_s; });
      INFO(driveName(drive) << ", CoM " << lumpedAnalytic(c, c.variant).com_x_m
                            << " m: turning torque " << turningTorque(phys, t0, t1)
                            << " N·m (model " << turningTorque(model, t0, t1) << "), yaw rate " << w
                            << " rad/s of 0.1, track "
                            << effectiveTrack(phys, c.robot.wheel_radius_m, t0, t1) << " m (model "
                            << turnFigures(coefficients(lumpedAnalytic(c, c.variant)), 0.1).L_m
                            << ")");
      CHECK(turningTorque(phys, t0, t1) ==
            Approx(turningTorque(model, t0, t1)).epsilon(kAxleLoads));
      CHECK(w == Approx(0.1).epsilon(kAxleLoads));
      CHECK(effectiveTrack(phys, c.robot.wheel_radius_m, t0, t1) ==
            Approx(turnFigures(coefficients(lumpedAnalytic(c, c.variant)), 0.1).L_m)
                .epsilon(kAxleLoads));
    }
}

TEST_CASE(
    "CoM off the axle midline, on characterize's 0.2 m circle at 1 rad/s, both drives: yaw rate, "
    "effective track and skid moment as the extended model says") {
  // The circle where the inner side's wheels nearly stop: with a motor a wheel the inner front
  // (CoM ahead) or rear wheel brakes, regenerating, and the other one is held still by its motor's
  // friction; a model without those branches of the motor law reversed it (7-11 % off).
  SkidpadOptions o;
  constexpr double kRadius_m = 0.2;
  const double v = o.speed_m_s, w_cmd = v / kRadius_m;
  for (const DriveTopology drive : {DriveTopology::PerSide, DriveTopology::PerWheel})
    for (const double share : {-0.4, 0.4}) {
      const RunConfig c = circleRun(
          withComAt(share * test::defaultRun().robot.halfWheelbase(), drive), o, kRadius_m);
      const BackendResult phys = runPhysics(c);
      const AnalyticParams a = lumpedAnalytic(c, c.variant);
      const SkidSolution model =
          SkidSolver(a, kSlipRegularisation_m_s).solve(v, w_cmd, 0, 0, 0, nullptr);
      REQUIRE(model.converged);
      const double t1 = c.profile.duration(), t0 = t1 - 1.5;
      const double w = mean(phys, t0, t1, [](const LogRow& x) { return x.w_rad_s; });
      const double track = effectiveTrack(phys, a.R_m, t0, t1);
      const double model_track = (model.slip.u_right_m_s - model.slip.u_left_m_s) / w_cmd;
      const double model_moment = model.dissipation_W / w_cmd;
      INFO(driveName(drive) << ", CoM " << a.com_x_m << " m: yaw rate " << w << " rad/s of "
                            << w_cmd << ", track " << track << " m (model " << model_track
                            << "), skid moment " << slidingMoment(phys) << " N·m (model "
                            << model_moment << ")");
      CHECK(w == Approx(w_cmd).epsilon(kAxleLoads));
      CHECK(track == Approx(model_track).epsilon(kAxleLoads));
      CHECK(slidingMoment(phys) == Approx(model_moment).epsilon(kAxleLoads));
    }
}

TEST_CASE(
    "CoM off the axle midline, on characterize's circles (in place, 0.1 m, 0.2 m), both drives: "
    "the resistance moment b·(τR − τL)/R as the model's per-wheel solution gives it") {
  // characterize's own circles and columns: physics' side torques over its steady window against
  // the side torques the model's motors give on the robot's loads. On the 0.1 m circle at 2 rad/s
  // the centripetal load moves load across the axles as well as the sides; on the 0.2 m circle the
  // inner wheels of a motor a wheel brake and stop (the lumped in-place figures were off there by
  // up to 7 %, chained on the 0.1 m circle by up to 10 %).
  SkidpadOptions o;
  o.radii_m = {0.1, 0.2};
  for (const DriveTopology drive : {DriveTopology::PerSide, DriveTopology::PerWheel})
    for (const double share : {-0.4, 0.4}) {
      const RunConfig c = withComAt(share * test::defaultRun().robot.halfWheelbase(), drive);
      for (const SkidpadCircle& k : runSkidpad(c, o).circles) {
        INFO(driveName(drive) << ", CoM " << lumpedAnalytic(c, c.variant).com_x_m << " m, circle "
                              << k.radius_m << " m: resistance moment "
                              << k.measured.resistance_moment_Nm << " N·m (model "
                              << k.model.resistance_moment_Nm << ")");
        REQUIRE(k.usable());
        CHECK(k.measured.resistance_moment_Nm ==
              Approx(k.model.resistance_moment_Nm).epsilon(kAxleLoads));
      }
    }
}
