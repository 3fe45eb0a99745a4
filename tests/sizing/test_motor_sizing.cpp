// Motor sizing before the run (sizing/motor_sizing.h) and the defaults derived from the motor
// (control/derived_gains.h), against hand arithmetic from the test robot's URDF and the datasheets.
#include <catch2/catch.hpp>
#include <cmath>

#include "../io/temp_dir.h"
#include "control/derived_gains.h"
#include "io/embedded.h"
#include "scenario/scenario.h"
#include "sizing/motor_sizing.h"

using namespace amr;

namespace {
// The sizing is closed-form arithmetic on the same numbers as the hand values: rounding only.
constexpr double kSameArithmetic = 1e-9;
// The hand values take the URDF's inertias as printed, to 6 significant digits, where the loader
// sums the links' own tensors: the gain (one inertia) agrees to 1e-5, the turning torque (Iz and
// the wheels' parallel-axis terms added up, then scaled by b_eff²) to 1e-4.
constexpr double kUrdfDigits = 1e-4;
constexpr double kUrdfDigitsGains = 1e-5;
// The bundled motor is far too small for the 44 kg robot's turn (7.1 N·m against a 2.06 N·m
// stall torque) and the 24 V motor far enough (43 N·m): the checks ask for a factor 3 and 5, so
// neither verdict hangs on a detail of the model.
constexpr double kFarUndersized = 3.0;
constexpr double kFarAdequate = 5.0;

const std::string kHeavy = AMRTWIN_SOURCE_DIR "/tests/sizing/heavy_square.yaml";

// The heavy scenario with the adequate 24 V test motor instead of the bundled one.
std::string withBigMotor(const test::TempDir& dir) {
  for (const char* f : {"heavy_skid4.urdf", "big_motor_24v.yaml"})
    dir.write(f, readText(std::string(AMRTWIN_SOURCE_DIR "/tests/sizing/") + f).text);
  return dir.write("heavy_big.yaml", test::replaced(readText(kHeavy).text,
                                                    "../../urdf/motors/pololu_37d_12v_50to1.yaml",
                                                    "big_motor_24v.yaml"));
}

const SizingPoint& sizingCase(const MotorSizing& s, SizingCase kind) {
  for (const auto& p : s.cases)
    if (p.kind == kind) return p;
  FAIL("no such case");
  return s.cases.front();
}

// The Pololu 37D datasheet (urdf/motors/pololu_37d_12v_50to1.yaml) by hand, at its 12 V.
struct Pololu {
  double V = 12, I_stall = 5.5, I0 = 0.2, w0 = 200 * 2 * M_PI / 60, tau_stall = 21 * 0.0980665;
  double Ra = V / I_stall, Ke = (V - I0 * Ra) / w0, Kt = tau_stall / (I_stall - I0), eta = Kt / Ke,
         tau_f = Kt * I0, J_rotor = 3e-7 * 50 * 50;
};

// heavy_skid4.urdf by hand.
struct Heavy {
  double m = 44, R = 0.165, a = 0.256, b = 0.2775, mu = 0.5, mu_r = 0.002475 / 0.165, g = 9.81;
  double Iz = 3.70833 + 4 * (0.00763958 + 1.0 * (a * a + b * b));  // parallel axis
  double J_wheel = 0.0136125;
};

}  // namespace

TEST_CASE("sizing: the 44 kg robot with the bundled motor is undersized turning in place, by hand",
          "[sizing]") {
  const Scenario sc = loadScenario(kHeavy);
  const MotorSizing s = sizeMotors(sc.run);
  REQUIRE(s.undersized());
  const Pololu p;
  const Heavy h;
  CHECK(s.supply_V == 12);  // no driver.supply_V: the datasheet's nominal voltage
  CHECK(s.stall_torque_Nm == Approx(p.tau_stall).epsilon(kSameArithmetic));
  CHECK(s.no_load_speed_rad_s == Approx(p.w0).epsilon(kSameArithmetic));

  // In place at the profile's 1 rad/s and 2 rad/s², Coulomb's circle: sliding moment
  // μ·m·g·a·√(a²+b²)/b, rolling μr·m·g·b_eff, Iz_eff·α; side torque R·M/L_eff, two motors a side.
  const SizingPoint& turn = sizingCase(s, SizingCase::InPlaceTurn);
  const double b_eff = (h.a * h.a + h.b * h.b) / h.b;
  const double J = h.J_wheel + p.J_rotor;
  const double Iz_eff = h.Iz + 4 * J * b_eff * b_eff / (h.R * h.R);
  const double M = h.mu * h.m * h.g * h.a * std::hypot(h.a, h.b) / h.b +
                   h.mu_r * h.m * h.g * b_eff + Iz_eff * 2.0;
  const double tau = h.R * M / (2 * b_eff) / 2;
  const double w_wheel = 1.0 * b_eff / h.R;
  CHECK(turn.w_rad_s == 1.0);
  CHECK(turn.dw_rad_s2 == 2.0);
  CHECK(turn.torque_needed_Nm == Approx(tau).epsilon(kUrdfDigits));
  CHECK(turn.speed_needed_rad_s == Approx(w_wheel).epsilon(kSameArithmetic));
  // The motor at 12 V and that speed: η·Ke·(V − Ke·ω)/Ra − τf.
  CHECK(turn.torque_available_Nm ==
        Approx(p.eta * p.Ke * (p.V - p.Ke * w_wheel) / p.Ra - p.tau_f).epsilon(kSameArithmetic));
  CHECK(!turn.ok);
  CHECK(turn.torque_needed_Nm > kFarUndersized * s.stall_torque_Nm);
  CHECK(turn.speed_available_rad_s == 0);  // beyond the stall torque

  const std::string report = sizingReport(s, sc.run.name, sc.motor_path);
  CHECK(report.find("in-place turn") != std::string::npos);
  CHECK(report.find("amrtwin motor") != std::string::npos);
  CHECK(report.find("rpm") != std::string::npos);

  // Straight at 0.5 m/s and 0.5 m/s²: (m + 4J/R²)·a + μr·m·g over four motors, easy.
  const SizingPoint& acc = sizingCase(s, SizingCase::Acceleration);
  CHECK(acc.torque_needed_Nm ==
        Approx(((h.m + 4 * J / (h.R * h.R)) * 0.5 + h.mu_r * h.m * h.g) * h.R / 4)
            .epsilon(kSameArithmetic));
  CHECK(acc.speed_needed_rad_s == Approx(0.5 / h.R).epsilon(kSameArithmetic));
  CHECK(acc.ok);
}

TEST_CASE("sizing: an adequate motor is accepted, at its own rated voltage", "[sizing]") {
  const test::TempDir dir("sizing-big");
  const Scenario sc = loadScenario(withBigMotor(dir));
  const MotorSizing s = sizeMotors(sc.run);
  CHECK(s.supply_V == 24);
  CHECK_FALSE(s.undersized());
  CHECK(sizingReport(s, sc.run.name, sc.motor_path).empty());
  const SizingPoint& turn = sizingCase(s, SizingCase::InPlaceTurn);
  CHECK(turn.torque_available_Nm > kFarAdequate * turn.torque_needed_Nm);
}

TEST_CASE("sizing: the shipped worlds' motors suffice", "[sizing]") {
  for (const char* w : {"square_sharp_corners", "square_rounded_corners", "route_sharp_turns",
                        "route_smooth_turns"}) {
    INFO(w);
    const Scenario sc = loadScenario(std::string(AMRTWIN_SOURCE_DIR "/worlds/") + w + ".yaml");
    CHECK_FALSE(sizeMotors(sc.run).undersized());
    CHECK(sc.derived_defaults.empty());  // they give supply_V and both gains
  }
}

TEST_CASE("sizing: wheel PI gains derived from the motor and the wheel's inertia, by hand",
          "[sizing]") {
  const test::TempDir dir("sizing-gains");
  const Scenario sc = loadScenario(withBigMotor(dir));
  // big_motor_24v.yaml by hand: Ra = 24/40, Ke = (24 − 0.8·Ra)/ω0, Kt = 61.6/(40 − 0.8).
  const double Ra = 24.0 / 40, Ke = (24 - 0.8 * Ra) / (100 * 2 * M_PI / 60), Kt = 61.6 / 39.2;
  const Heavy h;
  // The lighter of m·R²/4 and Iz·R²/L², plus the wheel's spin and 100 g·cm² × 30² of rotor.
  const double J = std::min(h.m * h.R * h.R / 4, h.Iz * h.R * h.R / (4 * h.b * h.b)) + h.J_wheel +
                   100e-7 * 30 * 30;
  const double tau_m = J * Ra / (Kt * Ke);
  // Kp = 4·Ke, lowered to keep a gain margin of 2 (6 dB) on the slipping wheel (its spin and
  // rotor alone) at the run's step (control/derived_gains.h): at Nyquist the sampled loop's gain
  // is (Kp + Ki·dt/2)·(1 − a)/(Ke·(1 + a)), a = exp(−dt/τm(J_slip)), with Ki = Kp/τm. For this
  // motor on this light wheel the margin binds.
  const double J_slip = h.J_wheel + 100e-7 * 30 * 30, dt = sc.run.dt_s;
  const double a = std::exp(-dt / (J_slip * Ra / (Kt * Ke)));
  const double Kp_margin = Ke * (1 + a) / ((1 - a) * (1 + dt / (2 * tau_m)) * 2.0);
  REQUIRE(Kp_margin < 4 * Ke);
  CHECK(sc.run.gains.Kp_V_per_rad_s == Approx(Kp_margin).epsilon(kUrdfDigitsGains));
  CHECK(sc.run.gains.Ki_V_per_rad == Approx(Kp_margin / tau_m).epsilon(kUrdfDigitsGains));
  CHECK(sc.run.driver.supply_V == 24);
  CHECK(sc.derived_defaults.size() == 3);
  // A given Kp keeps the rule's Ki = Kp/τm.
  const Scenario given = loadScenario(dir.write(
      "kp.yaml", test::replaced(readText(dir.path("heavy_big.yaml")).text,
                                "limits:", "controller:\n  Kp_V_per_rad_s: 5.0\nlimits:")));
  CHECK(given.run.gains.Kp_V_per_rad_s == 5.0);
  CHECK(given.run.gains.Ki_V_per_rad == Approx(5.0 / tau_m).epsilon(kUrdfDigitsGains));
}
