#include "motor/datasheet_loader.h"

#include "io/embedded.h"
#include "scenario/yaml_reader.h"

namespace amr {
namespace {
constexpr double kRpmToRadPerS = 2.0 * 3.14159265358979323846 / 60.0;
constexpr double kKgCmToNm = 0.0980665;   // 1 kgf·cm = 9.80665 N × 0.01 m
constexpr double kGCm2ToKgM2 = 1e-7;      // 1 g·cm² = 1e-3 kg × 1e-4 m²
}  // namespace

MotorDatasheet loadMotorDatasheet(const std::string& path) {
  const TextFile f = readText(path);
  const YamlMap y(parseYaml(f.text, f.name), f.name, "");
  MotorDatasheet d;
  d.name = y.text("name", "motor");
  d.nominal_voltage_V = y.positive("nominal_voltage_V", 12.0);
  d.no_load_speed_rad_s = requirePositive(y.number("no_load_speed_rpm"), y.at("no_load_speed_rpm"), "rpm") * kRpmToRadPerS;
  d.no_load_current_A = y.nonNegative("no_load_current_A", 0.0);
  d.stall_current_A = requirePositive(y.number("stall_current_A"), y.at("stall_current_A"), "A");
  if (y.has("stall_torque_kgcm") == y.has("stall_torque_Nm"))
    throw InputError(y.here(), "exactly one of stall_torque_kgcm or stall_torque_Nm");
  d.stall_torque_Nm = y.has("stall_torque_kgcm") ? y.positive("stall_torque_kgcm", 0) * kKgCmToNm
                                                 : y.positive("stall_torque_Nm", 0);
  y.number("stall_torque_kgcm", 0);  // both keys are known
  y.number("stall_torque_Nm", 0);
  if (d.no_load_current_A >= d.stall_current_A)
    throw InputError(y.at("no_load_current_A"), "a no-load current below the stall current");
  if (y.has("max_efficiency_current_A")) {
    OperatingPoint p;
    p.current_A = y.positive("max_efficiency_current_A", 0);
    p.speed_rad_s = y.positive("max_efficiency_speed_rpm", 0) * kRpmToRadPerS;
    p.torque_Nm = y.positive("max_efficiency_torque_Nm", 0);
    d.max_efficiency = p;
  } else {
    y.number("max_efficiency_speed_rpm", 0);
    y.number("max_efficiency_torque_Nm", 0);
  }
  if (y.has("max_output_power_W")) d.max_output_power_W = y.positive("max_output_power_W", 0);
  if (y.has("quoted_torque_constant_Nm_per_A"))
    d.quoted_torque_constant_Nm_per_A = y.positive("quoted_torque_constant_Nm_per_A", 0);
  d.gear_ratio = y.positive("gear_ratio", 1.0);
  d.assumed_inductance_H = y.nonNegative("assumed_inductance_mH", 1.0) * 1e-3;
  d.assumed_rotor_inertia_kgm2 = y.nonNegative("assumed_rotor_inertia_gcm2", 0.0) * kGCm2ToKgM2;
  y.finish();
  return d;
}

}  // namespace amr
