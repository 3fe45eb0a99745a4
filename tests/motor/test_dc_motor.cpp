// Closed forms of the DC motor (eqs 12-13) against the model, as MuJoCo's DCMotorTest does.
#include <catch2/catch.hpp>
#include <cmath>

#include "motor/dc_motor.h"

using namespace amr;

namespace {
// The datasheet-derived Pololu 37D parameters, rounded as the datasheet is.
MotorParams pololu() {
  MotorParams p;
  p.Ra_ohm = 12.0 / 5.5;
  p.Ke_V_s_per_rad = (12.0 - 0.2 * p.Ra_ohm) / (200 * 2 * M_PI / 60);
  p.efficiency = (2.06 / 5.3) / p.Ke_V_s_per_rad;
  p.friction_torque_Nm = 2.06 / 5.3 * 0.2;
  p.La_H = 1e-3;
  return p;
}
// Machine precision on O(1) quantities, times a few operations.
constexpr double kExact = 1e-12;
// Twenty exact steps against the exponential evaluated at once: the steps' rounding accumulates
// over 20 multiplications by exp(−dt·Ra/La), still below 1e-10.
constexpr double kTwentySteps = 1e-10;
// The reference is a 200000-point midpoint rule: its error, (dt/n)²-small, is far below this, but
// its sum of 2e5 terms rounds to ~1e-11 relative.
constexpr double kQuadrature = 1e-9;
// The energy balance of one step is exact in closed form; the three terms' rounding is ~1e-15 of
// their size, 1e-11 keeps room for i_mean and i²_mean computed separately.
constexpr double kEnergyBalance = 1e-11;
}  // namespace

TEST_CASE("stall: 12 V at zero speed settles to V/Ra and, moving, gives the stall torque") {
  const MotorParams p = pololu();
  const MotorIntegrator m(p, 1e-3);
  double i = 0;
  for (int k = 0; k < 100; ++k) i = m.step(i, 12.0, 0.0).i_end_A;  // 100 ms >> La/Ra = 0.46 ms
  CHECK(i == Approx(5.5).epsilon(kExact));
  // Just above zero speed the kinetic friction acts: τ = Kt(I_stall − I0) = 2.06 N·m.
  CHECK(motorTorque(p, 5.5, 1.0) == Approx(2.06).epsilon(kExact));
}

TEST_CASE("no-load: 12 V at 200 rpm draws I0 and gives zero output torque") {
  const MotorParams p = pololu();
  const double w0 = 200 * 2 * M_PI / 60;
  const MotorIntegrator m(p, 1e-3);
  double i = 0;
  for (int k = 0; k < 100; ++k) i = m.step(i, 12.0, w0).i_end_A;
  CHECK(i == Approx(0.2).epsilon(kExact));
  CHECK(std::abs(motorTorque(p, i, w0)) < kExact);
}

TEST_CASE("step response equals the exact exponential at every step, whatever the step") {
  const MotorParams p = pololu();
  const double tau_e = p.La_H / p.Ra_ohm, V = 6.0, w = 3.0, i0 = 0.5;
  const double i_ss = (V - p.Ke_V_s_per_rad * w) / p.Ra_ohm;
  for (double dt : {1e-5, 1e-4, 1e-3, 5e-3}) {
    const MotorIntegrator m(p, dt);
    double i = i0;
    for (int k = 1; k <= 20; ++k) {
      i = m.step(i, V, w).i_end_A;
      CHECK(i == Approx(i_ss + (i0 - i_ss) * std::exp(-k * dt / tau_e)).epsilon(kTwentySteps));
    }
  }
}

TEST_CASE("mean and mean-square current over a step match quadrature of the exponential") {
  const MotorParams p = pololu();
  const double dt = 1e-3, V = 9.0, w = 5.0, i0 = -0.4;
  const auto s = MotorIntegrator(p, dt).step(i0, V, w);
  const double tau_e = p.La_H / p.Ra_ohm, i_ss = (V - p.Ke_V_s_per_rad * w) / p.Ra_ohm;
  const int n = 200000;
  double mean = 0, sq = 0;
  for (int k = 0; k < n; ++k) {  // midpoint rule, error ~ (dt/n)² : far below the check
    const double t = (k + 0.5) * dt / n, i = i_ss + (i0 - i_ss) * std::exp(-t / tau_e);
    mean += i / n;
    sq += i * i / n;
  }
  CHECK(s.i_mean_A == Approx(mean).epsilon(kQuadrature));
  CHECK(s.i2_mean_A2 == Approx(sq).epsilon(kQuadrature));
  // (13) times i, integrated: V·∫i = Ra·∫i² + ½La(i1² − i0²) + Ke·ω·∫i, exactly.
  const double lhs = V * s.i_mean_A * dt;
  const double rhs = p.Ra_ohm * s.i2_mean_A2 * dt +
                     0.5 * p.La_H * (s.i_end_A * s.i_end_A - i0 * i0) +
                     p.Ke_V_s_per_rad * w * s.i_mean_A * dt;
  CHECK(lhs == Approx(rhs).epsilon(kEnergyBalance));
}

TEST_CASE("the gearbox loses power in both directions") {
  const MotorParams p = pololu();
  // Motoring: mechanical output below the electromagnetic power Ke·ω·i.
  CHECK(motorTorque(p, 2.0, 10.0) * 10.0 < p.Ke_V_s_per_rad * 2.0 * 10.0);
  // Regenerating (i·ω < 0): the wheel puts in more than the electrical side gets back.
  const double mech_in = -motorTorque(p, -2.0, 10.0) * 10.0,
               elec_out = p.Ke_V_s_per_rad * 2.0 * 10.0;
  CHECK(mech_in > elec_out);
  CHECK(currentForTorque(p, motorTorque(p, 1.3, 4.0), 4.0) == Approx(1.3).epsilon(kExact));
  CHECK(currentForTorque(p, motorTorque(p, -1.3, 4.0), 4.0) == Approx(-1.3).epsilon(kExact));
}

TEST_CASE("the driver clamps to the supply and to its current limit") {
  const MotorParams p = pololu();
  DriverLimits d;
  d.supply_V = 12;
  auto c = limitVoltage(p, d, 15.0, 0.0);
  CHECK(c.V == 12.0);
  CHECK(c.voltage_saturated);
  d.current_limit_A = 2.0;
  c = limitVoltage(p, d, 12.0, 0.0);  // at rest: |V| <= Ra·I_limit
  CHECK(c.V == Approx(p.Ra_ohm * 2.0));
  CHECK(c.current_limited);
  CHECK_FALSE(limitVoltage(p, d, 1.0, 0.0).current_limited);
}
