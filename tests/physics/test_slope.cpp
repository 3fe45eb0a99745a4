// A sloped floor (floor.grade_percent, floor.grade_heading_deg): the ground plane tilted, gravity
// vertical. Straight uphill at constant speed each wheel carries its rolling resistance on the
// normal load m·g·cosθ/4 and a quarter of the slope's pull m·g·sinθ.
#include <catch2/catch.hpp>
#include <cmath>

#include "loop/analytic_backend.h"
#include "maneuvers.h"
#include "physics/physics_backend.h"

using namespace amr;
using test::mean;

namespace {
// Per-wheel torque on the climb against the closed form: one controller a side gives both wheels
// of a side the same torque, so the front/rear load transfer of the tilted chassis (CoM above the
// floor) moves rolling resistance between them but not the sum; what is left is the soft
// contacts' deflection and the speed loop's ripple. Measured: within 2e-5.
constexpr double kClimbTorque = 0.02;
// Extended model against physics on the climb: the same forces in a lumped model; the straight
// line's 2 % (test_engine_vs_model). Measured: torques within 1e-4, charge within 0.2 %.
constexpr double kClimbModel = 0.02;

RunConfig climb(double grade_percent) {
  RunConfig c = test::defaultRun();
  c.floor.grade_rad = std::atan(0.01 * grade_percent);
  c.floor.grade_heading_rad = 0.0;  // uphill along +x, the start heading
  c.profile = test::straight(0.2, 0.5, 3.0);
  return c;
}
}  // namespace

TEST_CASE(
    "slope: straight uphill at constant speed, each wheel's torque is μr·N·R + m·g·sinθ·R/4") {
  const RunConfig c = climb(10.0);
  const AnalyticParams p = lumpedAnalytic(c, c.variant);
  const double th = c.floor.grade_rad, R = p.R_m, v = 0.2;
  const double N = p.m_kg * p.g_m_s2 * std::cos(th) / 4;
  const double bearing_Nm = 0.25 * p.mu_v * R * R * (v / R);  // the backend's bearing drag
  const double expected = p.mu_r * N * R + p.m_kg * p.g_m_s2 * std::sin(th) * R / 4 + bearing_Nm;
  const BackendResult r = runPhysics(c);
  for (int k = 0; k < kWheels; ++k) {
    INFO("wheel " << k);
    CHECK(mean(r, 1.5, 3.2, [k](const LogRow& x) { return x.torque_Nm[k]; }) ==
          Approx(expected).epsilon(kClimbTorque));
  }
  CHECK(mean(r, 1.5, 3.2, [](const LogRow& x) { return x.v_m_s; }) ==
        Approx(v).epsilon(kClimbTorque));
  // The ledger stores the climb as potential energy: m·g·Δh over the distance driven.
  CHECK(r.ledger.potential_energy_change_J ==
        Approx(p.m_kg * p.g_m_s2 * std::sin(th) * r.distance_m).epsilon(kClimbTorque));
}

TEST_CASE(
    "slope: extended model against physics on the climb, and downhill regeneration in the ledger") {
  for (const double heading_deg : {0.0, 180.0}) {  // up, then down the same 10 % slope
    RunConfig c = climb(10.0);
    c.floor.grade_heading_rad = heading_deg * M_PI / 180;
    c.variant = Variant::Extended;
    const BackendResult phys = runPhysics(c), ext = runAnalytic(c);
    INFO("uphill heading " << heading_deg << " deg");
    for (int k : {kFrontLeft, kFrontRight}) {
      auto tau = [k](const LogRow& x) { return x.torque_Nm[k]; };
      CHECK(mean(ext, 1.5, 3.2, tau) == Approx(mean(phys, 1.5, 3.2, tau)).epsilon(kClimbModel));
    }
    CHECK(ext.ledger.potential_energy_change_J ==
          Approx(phys.ledger.potential_energy_change_J).epsilon(kClimbModel));
    CHECK(ext.charge_Ah == Approx(phys.charge_Ah).epsilon(kClimbModel));
    if (heading_deg != 0) {  // downhill: the slope drives the motors, which return energy
      CHECK(phys.ledger.regenerated_J > 0);
      CHECK(phys.ledger.potential_energy_change_J < 0);
    }
  }
}
