// The wheel-speed PI controller on numbers worked by hand: a motor of Ra = 1 Ω, Ke = 1 V·s/rad,
// no gearbox loss and no friction (so i_ff = τ_ff/Ke and V_ff = Ra·i_ff + Ke·ω*), gains Kp = 2
// V·s/rad and Ki = 2 V/rad, and a 0.5 s step: every value below is a short sum of halves.
#include <catch2/catch.hpp>

#include "control/wheel_controller.h"
#include "unit_motor.h"

using namespace amr;

namespace {
// Every voltage here is a sum of a few binary fractions, exact in double, so the checks compare
// with ==: any difference is a change of the control law, not rounding.
constexpr double kDt_s = 0.5;

using amr::test::unitMotor;

ControllerGains unitGains() {
  ControllerGains g;
  g.Kp_V_per_rad_s = 2.0;
  g.Ki_V_per_rad = 2.0;
  return g;
}

DriverLimits supply(double V) {
  DriverLimits d;
  d.supply_V = V;
  return d;
}
}  // namespace

TEST_CASE("wheel PI: feed-forward plus Kp·e plus Ki·∫e dt, when nothing limits it") {
  const MotorIntegrator motor(unitMotor(), 1e-3);
  WheelSpeedController pi;
  const DriverLimits wide = supply(100.0);
  // At the target with no load: only the back-EMF Ke·ω* = 1 V.
  CHECK(pi.update(motor, wide, unitGains(), 1.0, 1.0, 0.0, kDt_s).V == 1.0);
  // Load torque 0.5 N·m at the target: i_ff = 0.5 A, V_ff = 1·0.5 + 1·1 = 1.5 V.
  CHECK(pi.update(motor, wide, unitGains(), 1.0, 1.0, 0.5, kDt_s).V == 1.5);
  // Error 1 rad/s: ∫e = 0.5 rad, V = 1 + 2·1 + 2·0.5 = 4 V; next step ∫e = 1 rad, V = 5 V.
  CHECK(pi.update(motor, wide, unitGains(), 1.0, 0.0, 0.0, kDt_s).V == 4.0);
  const VoltageCommand c = pi.update(motor, wide, unitGains(), 1.0, 0.0, 0.0, kDt_s);
  CHECK(c.V == 5.0);
  CHECK_FALSE(c.voltage_saturated);
  CHECK_FALSE(c.current_limited);
}

TEST_CASE("wheel PI anti-windup: a saturated output stops the integral growing") {
  const MotorIntegrator motor(unitMotor(), 1e-3);
  WheelSpeedController pi;
  // 3 V supply, error 1 rad/s: the first request is 1 + 2 + 2·0.5 = 4 V, clipped to 3 V. Ten
  // such steps would wind ∫e up to 5 rad without anti-windup; with it the integral stays 0.
  for (int k = 0; k < 10; ++k) {
    const VoltageCommand c = pi.update(motor, supply(3.0), unitGains(), 1.0, 0.0, 0.0, kDt_s);
    CHECK(c.V == 3.0);
    CHECK(c.voltage_saturated);
  }
  // At the target again, with room: V = V_ff + Ki·∫e = 1 + 2·0 = 1 V (wound up: 1 + 2·5 = 11 V).
  CHECK(pi.update(motor, supply(100.0), unitGains(), 1.0, 1.0, 0.0, kDt_s).V == 1.0);
}

TEST_CASE("wheel PI anti-windup: while saturated, an error that pulls back inside integrates") {
  const MotorIntegrator motor(unitMotor(), 1e-3);
  WheelSpeedController pi;
  // Wind ∫e to 2 rad with room to spare: four steps of e = 1 rad/s.
  for (int k = 0; k < 4; ++k) pi.update(motor, supply(100.0), unitGains(), 1.0, 0.0, 0.0, kDt_s);
  // Overspeed, e = −0.5 rad/s, 3 V supply: ∫e → 1.75 rad, request 1 − 1 + 3.5 = 3.5 V > 3 V, so
  // saturated, but the error lowers the output: conditional integration keeps it.
  const VoltageCommand c = pi.update(motor, supply(3.0), unitGains(), 1.0, 1.5, 0.0, kDt_s);
  CHECK(c.voltage_saturated);
  CHECK(c.V == 3.0);
  // At the target with room: V = 1 + 2·1.75 = 4.5 V (had the integral frozen at 2 rad: 5 V).
  CHECK(pi.update(motor, supply(100.0), unitGains(), 1.0, 1.0, 0.0, kDt_s).V == 4.5);
}

TEST_CASE("wheel PI anti-windup: the driver's current limit counts as a limit too") {
  const MotorIntegrator motor(unitMotor(), 1e-3);
  WheelSpeedController pi;
  DriverLimits d = supply(100.0);
  d.current_limit_A = 1.0;  // at ω = 0 the voltage window is ±Ra·1 A = ±1 V
  const VoltageCommand c = pi.update(motor, d, unitGains(), 1.0, 0.0, 0.0, kDt_s);
  CHECK(c.current_limited);
  CHECK(c.V == 1.0);
  // The integral did not move: at the target, V = Ke·ω* = 1 V.
  CHECK(pi.update(motor, supply(100.0), unitGains(), 1.0, 1.0, 0.0, kDt_s).V == 1.0);
}
