// Contact physics responds to its inputs as physics does, so no replay of the model could pass.
#include <catch2/catch.hpp>
#include <cmath>

#include "maneuvers.h"
#include "physics/physics_backend.h"
#include "report/summary_json.h"

using namespace amr;
using test::mean;

namespace {
// μ 1.0 → 0.6 scales the sliding part of the in-place torque by 0.6 and leaves rolling
// resistance and bearing drag (~10 % of it) alone: the torque falls below 0.7×.
constexpr double kLowFrictionTorqueAtMost = 0.7;
// 5 kg on 8 kg is +62 % mass: sliding, rolling and acceleration forces scale with it and copper
// loss with their square, the motors' idle friction does not: at least +30 % charge.
constexpr double kPayloadChargeAtLeast = 1.3;
// In place, the lumped sliding, rolling and drag terms are the circle's closed forms; 1 % covers
// the soft contacts' small load shift under the turning torque.
constexpr double kTrackScaling = 0.01;

double turningTorque(const BackendResult& r) {
  double s = 0;
  for (int k = 0; k < kWheels; ++k)
    s += std::abs(mean(r, 1.0, 3.0, [k](const LogRow& x) { return x.torque_Nm[k]; }));
  return s / kWheels;
}
double slip(const BackendResult& r) {
  double s = 0;
  for (const auto& w : r.wheel_contact) s += w.slip_longitudinal_rms_m_s + w.slip_lateral_rms_m_s;
  return s;
}
RunConfig withFloor(double lateral_friction) {
  RunConfig c = test::defaultRun();
  c.floor.lateral_friction = lateral_friction;
  return c;
}
}  // namespace

TEST_CASE("a lower floor friction lowers the turning torque and raises the slip") {
  RunConfig hi = withFloor(1.0), lo = withFloor(0.6);
  hi.profile = lo.profile = test::turnInPlace(2.0, 6.0, 3.0);
  const BackendResult rh = runPhysics(hi), rl = runPhysics(lo);
  // The skid moment scales with μ: 0.6× on the sliding part of the torque.
  CHECK(turningTorque(rl) < kLowFrictionTorqueAtMost * turningTorque(rh));
  const Scenario sc = loadScenario(AMRTWIN_SOURCE_DIR "/worlds/square_rounded_corners.yaml");
  RunConfig a = sc.run, b = sc.run;
  b.floor.lateral_friction = 0.4;
  CHECK(slip(runPhysics(b)) > slip(runPhysics(a)));
}

TEST_CASE("a payload raises the charge") {
  const Scenario sc = loadScenario(AMRTWIN_SOURCE_DIR "/worlds/square_rounded_corners.yaml");
  RunConfig heavy = sc.run;
  addPayload(heavy, 5.0);
  CHECK(heavy.robot.mass_kg == Approx(13.0));
  CHECK(runPhysics(heavy).charge_Ah > kPayloadChargeAtLeast * runPhysics(sc.run).charge_Ah);
}

TEST_CASE("a wider track lowers the in-place turning torque as a/√(a²+b²) says (Coulomb circle)") {
  RunConfig narrow = test::defaultRun(), wide = narrow;
  RobotDescription d = wide.robot.description;
  for (auto& j : d.joints) j.origin.p.y() *= 0.18 / 0.14;  // b: 0.14 → 0.18 m
  wide.robot = buildRobotModel(d);
  narrow.profile = wide.profile = test::turnInPlace(2.0, 6.0, 3.0);
  const BackendResult rn = runPhysics(narrow), rw = runPhysics(wide);
  // The sliding part μ·N·R·a/√(a²+b²) falls with b (the pyramid's μ·N·R·a/b would fall faster);
  // rolling resistance μr·N·R does not, and the viscous bearing drag grows with the rim speed
  // ω·(a²+b²)/b.
  const AnalyticParams a = lumpedAnalytic(narrow, narrow.variant);
  const double N = a.m_kg * a.g_m_s2 / 4;
  auto predicted = [&](double b) {
    const double h2 = a.a_m * a.a_m + b * b;
    return a.mu_s * N * a.R_m * a.a_m / std::sqrt(h2) + a.mu_r * N * a.R_m +
           0.25 * a.mu_v * a.R_m * 2.0 * h2 / b;
  };
  CHECK(turningTorque(rw) / turningTorque(rn) ==
        Approx(predicted(0.18) / predicted(0.14)).epsilon(kTrackScaling));
}

TEST_CASE("two identical physics runs give identical results") {
  const Scenario sc = loadScenario(AMRTWIN_SOURCE_DIR "/worlds/square_sharp_corners.yaml");
  CHECK(backendJson(runPhysics(sc.run)).dump() == backendJson(runPhysics(sc.run)).dump());
}
