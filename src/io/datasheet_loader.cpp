#include "io/datasheet_loader.h"

#include "common/input_limits.h"
#include "common/units.h"
#include "io/embedded.h"
#include "io/yaml_reader.h"

namespace amr {
namespace {
constexpr double kKgCmToNm = 0.0980665;  // 1 kgf·cm = 9.80665 N × 0.01 m
constexpr double kGCm2ToKgM2 = 1e-7;     // 1 g·cm² = 1e-3 kg × 1e-4 m²
constexpr double kMhToH = 1e-3;
}  // namespace

MotorDatasheet loadMotorDatasheet(const std::string& path) {
  const TextFile f = readText(path);
  const YamlMap y(parseYaml(f.text, f.name), f.name, "");
  MotorDatasheet d;
  d.name = y.text("name", d.name);
  d.nominal_voltage_V =
      y.number("nominal_voltage_V", d.nominal_voltage_V, limits::kNominalVoltage_V);
  d.no_load_speed_rad_s = rpmToRadPerS(y.number("no_load_speed_rpm", limits::kMotorSpeed_rpm));
  d.no_load_current_A = y.number("no_load_current_A", d.no_load_current_A, limits::kCurrent_A);
  d.stall_current_A = y.number("stall_current_A", limits::kCurrentLimit_A);
  if (y.has("stall_torque_kgcm") == y.has("stall_torque_Nm"))
    throw InputError(y.here(), "exactly one of stall_torque_kgcm or stall_torque_Nm");
  d.stall_torque_Nm = y.has("stall_torque_kgcm")
                          ? y.number("stall_torque_kgcm", limits::kStallTorque_kgcm) * kKgCmToNm
                          : y.number("stall_torque_Nm", limits::kStallTorque_Nm);
  y.number("stall_torque_kgcm", 0);  // both keys are known
  y.number("stall_torque_Nm", 0);
  if (d.no_load_current_A >= d.stall_current_A)
    throw InputError(y.at("no_load_current_A"), "a no-load current below the stall current");
  if (y.has("max_efficiency_current_A")) {
    OperatingPoint p;
    p.current_A = y.number("max_efficiency_current_A", limits::kCurrentLimit_A);
    p.speed_rad_s = rpmToRadPerS(y.number("max_efficiency_speed_rpm", limits::kMotorSpeed_rpm));
    p.torque_Nm = y.number("max_efficiency_torque_Nm", limits::kStallTorque_Nm);
    d.max_efficiency = p;
  } else {
    y.number("max_efficiency_speed_rpm", 0);
    y.number("max_efficiency_torque_Nm", 0);
  }
  if (y.has("max_output_power_W"))
    d.max_output_power_W = y.number("max_output_power_W", limits::kPower_W);
  if (y.has("quoted_torque_constant_Nm_per_A"))
    d.quoted_torque_constant_Nm_per_A =
        y.number("quoted_torque_constant_Nm_per_A", limits::kTorqueConstant_Nm_per_A);
  d.gear_ratio = y.number("gear_ratio", d.gear_ratio, limits::kGearRatio);
  // In the file's units; absent, MotorDatasheet's own.
  if (y.has("assumed_inductance_mH"))
    d.assumed_inductance_H = y.number("assumed_inductance_mH", limits::kInductance_mH) * kMhToH;
  if (y.has("assumed_rotor_inertia_gcm2"))
    d.assumed_rotor_inertia_kgm2 =
        y.number("assumed_rotor_inertia_gcm2", limits::kRotorInertia_gcm2) * kGCm2ToKgM2;
  y.finish();
  return d;
}

}  // namespace amr
