#include <catch2/catch.hpp>

#include "../analytic/easy_params.h"
#include "motor/dc_motor.h"
#include "sim/inverse_run.h"

using namespace amr;

TEST_CASE("gradient follows numpy.gradient on a non-uniform grid") {
  // y = x² on x = 0, 1, 3: interior second-order formula is exact for a quadratic: 2·1 = 2.
  const auto g = gradient({0, 1, 9}, {0, 1, 3});
  CHECK(g[0] == Approx(1.0));  // (1 − 0)/1
  CHECK(g[1] == Approx(2.0));
  CHECK(g[2] == Approx(4.0));  // (9 − 1)/2
  CHECK(trapezoidIntegral({1, 1, 3}, {0, 1, 2}) == Approx(3.0));
}

TEST_CASE("inverse at constant speed: rolling and viscous resistance only, currents by (12)") {
  const AnalyticParams p = test::easy(Variant::Paper);  // ω = 0: sgn(0) = 0, no sliding term
  MotorParams m;
  SampledProfile prof{{0, 0.5, 1.0}, {1, 1, 1}, {0, 0, 0}, {}, {}};
  const InverseOutput out = runInverse(prof, p, m, DriverLimits{}, 0.32);
  // F = 1 + 0.5 = 1.5 N; each side 0.75 N → 0.075 N·m, each motor 0.0375 N·m at 10 rad/s.
  for (const auto& r : out.rows) {
    CHECK(r.dyn.tau_left_Nm == Approx(0.075));
    CHECK(r.current_left_A == Approx(currentForTorque(m, 0.0375, 10.0)));
    CHECK(r.voltage_left_V == Approx(m.Ra_ohm * r.current_left_A + m.Ke_V_s_per_rad * 10.0));
  }
  CHECK(out.totals.paper_integrated_torque_Nms == Approx(0.15));
  CHECK(out.totals.paper_current_figure_As == Approx(0.15 / 0.32));
  const double P = 4 * out.rows[0].voltage_left_V * out.rows[0].current_left_A;
  CHECK(out.totals.energy_Wh == Approx(P / 3600.0));
}
