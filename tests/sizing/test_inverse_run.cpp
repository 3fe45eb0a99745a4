#include <catch2/catch.hpp>
#include <cmath>
#include <vector>

#include "../analytic/easy_params.h"
#include "motor/dc_motor.h"
#include "sizing/inverse_run.h"

using namespace amr;

TEST_CASE("gradient follows numpy.gradient on a non-uniform grid, one sample at a time") {
  // y = x² on x = 0, 1, 3: interior second-order formula is exact for a quadratic: 2·1 = 2.
  GradientWindow<1> win;
  GradientWindow<1>::Values g{};
  CHECK_FALSE(win.push(0, {0}, g));
  REQUIRE(win.push(1, {1}, g));
  CHECK(g[0] == Approx(1.0));  // (1 − 0)/1
  REQUIRE(win.push(3, {9}, g));
  CHECK(g[0] == Approx(2.0));
  CHECK(win.last()[0] == Approx(4.0));  // (9 − 1)/2
}

TEST_CASE(
    "inverse of a sampled profile: derivatives by numpy.gradient, integrals by the trapezoid "
    "rule") {
  const AnalyticParams p = test::easy(Variant::Paper);
  MotorParams m;
  m.La_H = 0;  // V = Ra·i + Ke·ω: no di/dt
  // v = t² on t = 0, 1, 3: dv/dt by gradient is 1, 2, 4 (the case above).
  SampledProfile prof{{0, 1, 3}, {0, 1, 9}, {0, 0, 0}, {}, {}};
  std::vector<InverseRow> rows;
  const InverseTotals T = runInverse(prof, p, m, DriverLimits{}, DriveTopology::PerWheel, 0.32,
                                     [&](const InverseRow& r) { rows.push_back(r); });
  REQUIRE(rows.size() == 3);
  CHECK(rows[0].dv_m_s2 == Approx(1.0));
  CHECK(rows[1].dv_m_s2 == Approx(2.0));
  CHECK(rows[2].dv_m_s2 == Approx(4.0));
  double integral = 0;
  for (size_t k = 1; k < rows.size(); ++k)
    integral += 0.5 *
                (std::abs(rows[k].dyn.tau_left_Nm) + std::abs(rows[k].dyn.tau_right_Nm) +
                 std::abs(rows[k - 1].dyn.tau_left_Nm) + std::abs(rows[k - 1].dyn.tau_right_Nm)) *
                (rows[k].t_s - rows[k - 1].t_s);
  CHECK(T.paper_integrated_torque_Nms == Approx(integral));
  CHECK(T.duration_s == 3.0);
}

TEST_CASE("inverse at constant speed: rolling and viscous resistance only, currents by (12)") {
  const AnalyticParams p = test::easy(Variant::Paper);  // ω = 0: sgn(0) = 0, no sliding term
  MotorParams m;
  SampledProfile prof{{0, 0.5, 1.0}, {1, 1, 1}, {0, 0, 0}, {}, {}};
  std::vector<InverseRow> rows;
  const InverseTotals totals = runInverse(prof, p, m, DriverLimits{}, DriveTopology::PerWheel, 0.32,
                                          [&](const InverseRow& r) { rows.push_back(r); });
  REQUIRE(rows.size() == 3);
  // F = 1 + 0.5 = 1.5 N; each side 0.75 N → 0.075 N·m, each motor 0.0375 N·m at 10 rad/s.
  for (const auto& r : rows) {
    CHECK(r.dyn.tau_left_Nm == Approx(0.075));
    CHECK(r.current_left_A == Approx(currentForTorque(m, 0.0375, 10.0)));
    CHECK(r.voltage_left_V == Approx(m.Ra_ohm * r.current_left_A + m.Ke_V_s_per_rad * 10.0));
  }
  CHECK(totals.paper_integrated_torque_Nms == Approx(0.15));
  CHECK(totals.paper_current_figure_As == Approx(0.15 / 0.32));
  const double P = 4 * rows[0].voltage_left_V * rows[0].current_left_A;
  CHECK(totals.energy_Wh == Approx(P / 3600.0));
}

TEST_CASE("inverse, one motor a side: the whole side torque on one motor, the bus over two") {
  // The constant-speed case above: each side 0.075 N·m at 10 rad/s. Per wheel each of a side's
  // two motors gives half of it, per side its one motor all of it. Driving, (12) inverted is
  // i = (τ + τf)/Kt, so per side i = (0.075 + τf)/Kt = 2·i_per_wheel − τf/Kt: twice the current
  // less one no-load current, because the side has one motor's friction instead of two.
  const AnalyticParams p = test::easy(Variant::Paper);
  MotorParams m;
  m.La_H = 0;  // V = Ra·i + Ke·ω at every row
  const SampledProfile prof{{0, 0.5, 1.0}, {1, 1, 1}, {0, 0, 0}, {}, {}};
  std::vector<InverseRow> wheel_rows, side_rows;
  const InverseTotals per_wheel =
      runInverse(prof, p, m, DriverLimits{}, DriveTopology::PerWheel, 0.32,
                 [&](const InverseRow& r) { wheel_rows.push_back(r); });
  const InverseTotals per_side =
      runInverse(prof, p, m, DriverLimits{}, DriveTopology::PerSide, 0.32,
                 [&](const InverseRow& r) { side_rows.push_back(r); });
  REQUIRE(side_rows.size() == 3);
  const double Kt = m.Kt_Nm_per_A(), I0 = m.friction_torque_Nm / Kt;  // [N·m/A], [A]
  const double i_side = (0.075 + m.friction_torque_Nm) / Kt;          // [A]
  const double V_side = m.Ra_ohm * i_side + m.Ke_V_s_per_rad * 10.0;  // [V]
  for (size_t k = 0; k < side_rows.size(); ++k) {
    CHECK(side_rows[k].dyn.tau_left_Nm == Approx(0.075));
    CHECK(side_rows[k].current_left_A == Approx(i_side));
    CHECK(side_rows[k].current_right_A == Approx(i_side));
    CHECK(side_rows[k].current_left_A == Approx(2 * wheel_rows[k].current_left_A - I0));
    CHECK(side_rows[k].voltage_left_V == Approx(V_side));
    CHECK(side_rows[k].bus_power_W == Approx(2 * V_side * i_side));  // two motors, not four
  }
  // 1 s at that power; the torque figures are the robot's, the same for either drive.
  CHECK(per_side.energy_Wh == Approx(2 * V_side * i_side / 3600.0));
  CHECK(per_side.charge_Ah == Approx(per_side.energy_Wh / DriverLimits{}.supply_V));
  CHECK(per_side.peak_motor_current_A == Approx(i_side));
  CHECK(per_side.paper_integrated_torque_Nms == Approx(per_wheel.paper_integrated_torque_Nms));
  // The totals say which motors they drove (the summary's paper_block: tests/report).
  CHECK(per_side.drive == DriveTopology::PerSide);
  CHECK(per_wheel.drive == DriveTopology::PerWheel);
}
