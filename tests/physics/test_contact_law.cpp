// The wheel contact law: Coulomb's friction circle (the default), the ellipse, and the pyramid
// kept as a named option (its in-place fact is in test_engine_vs_model). Closed forms of the
// circle's in-place turn for wheels at (±a, ±b) with equal loads N, turning at ω (the friction at
// each wheel then points at the centre, its slip velocity is radial, and no yaw moment remains
// from sliding friction):
//   rim speed u = ω(a²+b²)/b,  drive torque μ·N·R·a/√(a²+b²),  sliding power μ·N·ω·a·√(a²+b²)/b.
#include <catch2/catch.hpp>
#include <cmath>

#include "io/embedded.h"
#include "maneuvers.h"
#include "physics/bullet_robot.h"
#include "physics/physics_backend.h"
#include "report/summary_json.h"
#include "urdf/urdf_loader.h"

using namespace amr;
using test::mean;

namespace {
// In place: the closed forms hold for equal loads and exact Coulomb friction; what is left is the
// front/rear load split of the soft contacts (CoM on the axle midline, so a fraction of a percent)
// and the wheel loops' settling within the averaging window.
constexpr double kInPlaceClosedForm = 0.02;
// Coulomb's bound from the impulses: the solver lands on the boundary to rounding.
constexpr double kCoulombBoundRounding = 1e-9;
// The force opposes the slip of its own contact exactly when its block is solved; the other
// wheels' blocks solved after it in the same iteration turn that slip slightly (0.1 % in angle
// after 20 iterations, measured).
constexpr double kSlipAlignmentCos = 0.99;
// [m/s] A contact counts as sliding above 1 cm/s: below it the slip direction is the solver's
// residue, not a direction the friction can oppose (the spin-up here slides at ~0.1-1 m/s).
constexpr double kSlidingSpeed_m_s = 1e-2;
// The pyramid bounds each axis by μN, so its resultant reaches up to √2·μN on the diagonal; 10 %
// over Coulomb's bound is far beyond rounding and shows that it is not the circle.
constexpr double kPyramidBeyondCoulomb = 1.1;

struct InPlace {
  double yaw_rad_s;                                    // measured
  std::array<double, kWheels> speed_rad_s, torque_Nm;  // magnitudes, means over the window
};

InPlace turnInPlace(RunConfig c, double heading) {
  c.profile = test::turnInPlace(2.0, 6.0, 3.0);
  c.start = {0, 0, heading};
  const BackendResult r = runPhysics(c);
  InPlace out{};
  out.yaw_rad_s = mean(r, 1.0, 3.0, [](const LogRow& x) { return x.w_rad_s; });
  for (int k = 0; k < kWheels; ++k) {
    out.speed_rad_s[k] =
        std::abs(mean(r, 1.0, 3.0, [k](const LogRow& x) { return x.wheel_speed_rad_s[k]; }));
    out.torque_Nm[k] = std::abs(mean(r, 1.0, 3.0, [k](const LogRow& x) { return x.torque_Nm[k]; }));
  }
  return out;
}

RunConfig longRobot() {
  RunConfig c = test::defaultRun();
  const TextFile f = readText(AMRTWIN_SOURCE_DIR "/tests/physics/amr_skid4_long.urdf");
  c.robot = buildRobotModel(loadUrdf(f.text, f.name));
  return c;
}
}  // namespace

TEST_CASE(
    "circle and ellipse, in place: rim speed, drive torque and power follow the closed forms at "
    "any heading") {
  // The ellipse with k = μ_lat/μ_long: the same balance with b² + k²a² for a² + b², so
  // u = ω(b² + k²a²)/b, torque μ_lat·N·R·a/√(b² + k²a²), power μ_lat·N·ω·a·√(b² + k²a²)/b.
  for (const double ratio : {1.0, 1.25}) {
    RunConfig c = test::defaultRun();
    if (ratio != 1.0) useEllipse(c.physics, ratio);
    const AnalyticParams p = lumpedAnalytic(c, c.variant);
    const double a = p.a_m, b = p.L_m / 2, R = p.R_m, N = p.m_kg * p.g_m_s2 / 4;
    const double c_bearing = 0.25 * p.mu_v * R * R;  // as the backend applies it [N·m·s]
    const double hyp = std::hypot(b, a / ratio);
    for (double heading : {0.0, 0.5, 1.2}) {
      const InPlace t = turnInPlace(c, heading);
      INFO("μ_long/μ_lat " << ratio << ", heading " << heading << ", yaw rate " << t.yaw_rad_s);
      for (int k = 0; k < kWheels; ++k) {
        const double w = t.speed_rad_s[k];
        const double parasitic_Nm =
            p.mu_r * N * R + c_bearing * w;  // rolling resistance, bearing drag
        CHECK(R * w == Approx(t.yaw_rad_s * hyp * hyp / b).epsilon(kInPlaceClosedForm));
        CHECK(t.torque_Nm[k] ==
              Approx(p.mu_s * N * R * a / hyp + parasitic_Nm).epsilon(kInPlaceClosedForm));
        CHECK(t.torque_Nm[k] * w ==
              Approx(p.mu_s * N * t.yaw_rad_s * a * hyp / b + parasitic_Nm * w)
                  .epsilon(kInPlaceClosedForm));
      }
    }
  }
}

TEST_CASE(
    "circle, in place: the effective track is (a²+b²)/b² times the geometric one, for two "
    "geometries") {
  for (const RunConfig& c : {test::defaultRun(), longRobot()}) {
    const double a = c.robot.halfWheelbase(), b = c.robot.track_m / 2;
    const InPlace t = turnInPlace(c, 0.0);
    // ω = (u_r − u_l)/L_eff, the side speeds' difference over the measured yaw rate.
    const double right = 0.5 * (t.speed_rad_s[kFrontRight] + t.speed_rad_s[kRearRight]);
    const double left = 0.5 * (t.speed_rad_s[kFrontLeft] + t.speed_rad_s[kRearLeft]);
    const double track_eff =
        c.robot.wheel_radius_m * (right + left) / t.yaw_rad_s;  // left turns backwards
    INFO("a = " << a << " m, b = " << b << " m");
    CHECK(track_eff / (2 * b) == Approx((a * a + b * b) / (b * b)).epsilon(kInPlaceClosedForm));
  }
}

TEST_CASE("the ellipse with equal coefficients along and across the wheel is the circle") {
  RunConfig circle = test::defaultRun(), ellipse = circle;
  circle.profile = ellipse.profile = test::arc(0.2, 0.3, 0.5, 4.0, 1.0);
  useEllipse(ellipse.physics, 1.0);
  CHECK(backendJson(runPhysics(ellipse)).dump() == backendJson(runPhysics(circle)).dump());
}

TEST_CASE(
    "Coulomb: each wheel's resultant friction stays within μN and opposes its slip, while the "
    "pyramid exceeds μN") {
  const RunConfig base = test::defaultRun();
  const double mu = lumpedAnalytic(base, base.variant).mu_s;  // the combined wheel × floor friction
  auto worst = [&](ContactLaw law, double& min_cos) {
    RunConfig c = base;
    c.physics.contact_law = law;
    BulletRobot robot(c.robot, c.floor, c.physics, 9.81, 1e-3, {0, 0, 0},
                      c.motor.rotor_inertia_kgm2);
    for (int s = 0; s < 300; ++s) robot.step({0, 0, 0, 0});
    // Far beyond the friction bound (μ·N·R ≈ 0.59 N·m): every wheel slides, spinning the robot.
    double ratio = 0;
    min_cos = 1;
    for (int s = 0; s < 1500; ++s) {
      robot.step({-1.0, -1.0, 1.0, 1.0});
      for (const WheelContactRecord& r : robot.contacts()) {
        const double f = std::hypot(r.rolling_impulse_N_s, r.lateral_impulse_N_s);
        ratio = std::max(ratio, f / (mu * r.normal_impulse_N_s));
        const btVector3 v = robot.wheelPointVelocity(r.wheel, r.lever_arm);
        const double sl = v.dot(r.dir_rolling), sa = v.dot(r.dir_axle), slip = std::hypot(sl, sa);
        if (slip > kSlidingSpeed_m_s && f > 0)
          min_cos = std::min(
              min_cos, -(r.rolling_impulse_N_s * sl + r.lateral_impulse_N_s * sa) / (f * slip));
      }
    }
    return ratio;
  };
  double cos_circle, cos_pyramid;
  CHECK(worst(ContactLaw::Circle, cos_circle) <= 1.0 + kCoulombBoundRounding);
  CHECK(cos_circle > kSlipAlignmentCos);
  CHECK(worst(ContactLaw::Pyramid, cos_pyramid) > kPyramidBeyondCoulomb);
}
