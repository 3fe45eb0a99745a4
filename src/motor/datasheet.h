// Motor parameters from datasheet points, and a check that the points agree with each other.
// Everything here is SI at the output shaft; rpm and kg·cm are converted by the loader.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "motor/dc_motor.h"

namespace amr {

struct OperatingPoint {
  double speed_rad_s = 0;
  double torque_Nm = 0;
  double current_A = 0;
};

struct MotorDatasheet {
  std::string name = "motor";
  double nominal_voltage_V = 12;
  double no_load_speed_rad_s = 0;
  double no_load_current_A = 0;
  double stall_torque_Nm = 0;
  double stall_current_A = 0;
  std::optional<OperatingPoint> max_efficiency;  // a third point to check the other two
  std::optional<double> max_output_power_W;
  std::optional<double> quoted_torque_constant_Nm_per_A;  // e.g. the paper's estimate 0.32
  double gear_ratio = 1;
  double assumed_inductance_H = 1e-3;     // not on the datasheet: stated assumption
  double assumed_rotor_inertia_kgm2 = 0;  // at the motor shaft (before the gearbox)
};

struct DerivationCheck {
  std::string quantity;  // what was compared
  double datasheet = 0;  // the datasheet's figure
  double model = 0;      // what the derived parameters predict
  double relative_error = 0;
  bool contradicts = false;  // |relative_error| > kDatasheetConsistency
};

struct MotorDerivation {
  MotorParams params;
  std::vector<DerivationCheck> checks;
  std::vector<std::string> notes;  // the formulas used, for the printout
};

// Datasheet figures are rounded to two or three significant digits and measured on different
// units: a third point that misses the two-point linear model by more than this is flagged.
constexpr double kDatasheetConsistency = 0.05;

// Ra = V/I_stall; Ke = (V − I0·Ra)/ω0; Kt = τ_stall/(I_stall − I0); η = Kt/Ke; τf = Kt·I0;
// rotor inertia at the output = ratio²·J_rotor.
MotorDerivation deriveMotor(const MotorDatasheet& d);

}  // namespace amr
