// The battery model's closed forms (battery/battery.h) on a cell written here: Coulomb counting
// with Peukert's law, the R0 drop and the RC pair's relaxation.
#include <catch2/catch.hpp>
#include <cmath>

#include "battery/battery.h"

using namespace amr;

namespace {
constexpr double kDt_s = 1e-3;
// Discharge time against Q/I: the bound. Coulomb counting is exact per step, so the
// measured error is one step in 1800 s (6e-7); the bound catches a wrong unit or exponent.
constexpr double kDischargeTime = 5e-3;
// The RC relaxation's time constant read off the recovery to 1/e: one step of 1 ms in 30 s.
constexpr double kTimeConstant = 1e-4;
// The RC pair is integrated exactly per step: its voltage against the closed-form exponential is
// rounding, accumulated over 300 000 steps.
constexpr double kExactRc = 1e-9;
// One 1 ms step into a 30 s time constant charges the pair by dt/τ = 3e-5 of I·R1: far below 1 %
// of the instant R0 drop.
constexpr double kFirstStepRcShare = 0.01;

BatteryParams flatCell() {
  BatteryParams p;
  p.ideal = false;
  p.name = "flat";
  p.ocv_soc = {0, 1};
  p.ocv_V = {12, 12};  // a flat OCV: the current alone sets the time
  p.capacity_Ah = 2;
  p.rated_current_A = 2;
  p.R0_ohm = 0.05;
  p.rc = {{0.03, 30}};
  p.cutoff_V = 1;
  return p;
}
}  // namespace

TEST_CASE("battery: a constant current empties a flat-OCV cell in Q/I") {
  for (double peukert : {1.0, 1.2}) {
    BatteryParams p = flatCell();
    p.peukert_exponent = peukert;
    Battery b(p, 0, kDt_s);
    const double I = 4.0;  // 2C
    long steps = 0;
    while (b.soc() > 0) {
      b.stepCurrent(I);
      ++steps;
    }
    // Peukert: t = Q/I · (I_rated/I)^(k−1)
    const double expected_s =
        p.capacity_Ah * 3600 / I * std::pow(p.rated_current_A / I, peukert - 1);
    CHECK(static_cast<double>(steps) * kDt_s == Approx(expected_s).epsilon(kDischargeTime));
  }
}

TEST_CASE("battery: a current step drops the terminal voltage by R0·I, then the RC pair relaxes") {
  const BatteryParams p = flatCell();
  Battery b(p, 0, kDt_s);
  const double V0 = b.terminalVoltage(), I = 10.0;
  b.stepCurrent(I);
  // After one step the pair has charged by I·R1·(1 − e^(−dt/τ)) only.
  const double rc_first_step = I * p.rc[0].R_ohm * (1 - std::exp(-kDt_s / p.rc[0].tau_s));
  CHECK(V0 - b.terminalVoltage() == Approx(p.R0_ohm * I + rc_first_step).epsilon(kExactRc));
  CHECK(V0 - b.terminalVoltage() - p.R0_ohm * I < kFirstStepRcShare * p.R0_ohm * I);
  // Hold the current ten time constants, then release: the overpotential decays as e^(−t/τ).
  for (int k = 0; k < 300000; ++k) b.stepCurrent(I);
  b.stepCurrent(0);
  // 300 001 steps charged the pair to I·R1·(1 − e^(−t/τ)); the zero-current step decayed it once.
  const double tau = p.rc[0].tau_s, charged_s = 300001 * kDt_s;
  const double v_start = b.ocv() - b.terminalVoltage();
  CHECK(v_start ==
        Approx(I * p.rc[0].R_ohm * (1 - std::exp(-charged_s / tau)) * std::exp(-kDt_s / tau))
            .epsilon(kExactRc));
  long steps = 0;
  while (b.ocv() - b.terminalVoltage() > v_start * std::exp(-1.0)) {
    b.stepCurrent(0);
    ++steps;
  }
  CHECK(static_cast<double>(steps) * kDt_s == Approx(tau).epsilon(kTimeConstant));
}
