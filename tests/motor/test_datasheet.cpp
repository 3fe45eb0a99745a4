#include <catch2/catch.hpp>

#include "io/datasheet_loader.h"
#include "motor/datasheet.h"

using namespace amr;

namespace {
// The hand values are written to the digits given (Ra 7, Ke and Kt 6, η 4 significant): each
// tolerance is half a unit in the last digit or a little more.
constexpr double kSevenDigits = 1e-6;
constexpr double kSixDigits = 1e-5;
constexpr double kFourDigits = 1e-3;
}  // namespace

TEST_CASE("the Pololu 37D derivation gives the design figures and flags the contradictions") {
  const MotorDatasheet d =
      loadMotorDatasheet(AMRTWIN_SOURCE_DIR "/urdf/motors/pololu_37d_12v_50to1.yaml");
  CHECK(d.stall_torque_Nm == Approx(21 * 0.0980665));
  const MotorDerivation m = deriveMotor(d);
  // By hand: Ra = 12/5.5; Ke = (12 − 0.2·2.1818)/20.944; Kt = 21·0.0980665/5.3.
  CHECK(m.params.Ra_ohm == Approx(2.181818).epsilon(kSevenDigits));
  CHECK(m.params.Ke_V_s_per_rad == Approx(0.552118).epsilon(kSixDigits));
  CHECK(m.params.Kt_Nm_per_A() == Approx(0.388566).epsilon(kSixDigits));
  CHECK(m.params.efficiency == Approx(0.7038).epsilon(kFourDigits));
  CHECK(m.params.rotor_inertia_kgm2 == Approx(2500 * 3e-7));
  bool torque_flagged = false, speed_flagged = true, kt_flagged = false;
  for (const auto& c : m.checks) {
    if (c.quantity.rfind("torque at the max-efficiency", 0) == 0) torque_flagged = c.contradicts;
    if (c.quantity.rfind("speed at the max-efficiency", 0) == 0) speed_flagged = c.contradicts;
    if (c.quantity.rfind("quoted torque constant", 0) == 0) kt_flagged = c.contradicts;
  }
  CHECK(torque_flagged);       // 0.216 N·m stated, 0.179 predicted by the stall/no-load line
  CHECK_FALSE(speed_flagged);  // 180 rpm stated, 182.6 predicted
  CHECK(kt_flagged);           // the paper's 0.32 against 0.389
}

TEST_CASE("an efficiency above one is flagged as a contradiction") {
  MotorDatasheet d;
  d.nominal_voltage_V = 12;
  d.no_load_speed_rad_s = 20;
  d.no_load_current_A = 0.1;
  d.stall_current_A = 5;
  d.stall_torque_Nm = 5;  // Kt ≈ 1.02 > Ke ≈ 0.59
  const MotorDerivation m = deriveMotor(d);
  REQUIRE_FALSE(m.checks.empty());
  CHECK(m.checks[0].contradicts);
}
