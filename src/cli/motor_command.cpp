#include "cli/motor_command.h"

#include <cstdio>
#include <string>

#include "io/datasheet_loader.h"
#include "io/embedded.h"

namespace amr::cli {
namespace {

struct MotorArgs {
  std::string datasheet = std::string(kEmbeddedPrefix) + "urdf/motors/pololu_37d_12v_50to1.yaml";
};
MotorArgs args;

int runMotor(const std::string&) {
  const std::string& path = args.datasheet;
  const MotorDatasheet d = loadMotorDatasheet(path);
  const MotorDerivation m = deriveMotor(d);
  const MotorParams& p = m.params;
  std::printf("%s (%s)\n", d.name.c_str(), path.c_str());
  for (const auto& n : m.notes) std::printf("  %s\n", n.c_str());
  std::printf(
      "  Ra    = %.4f ohm\n  Ke    = %.4f V*s/rad\n  Kt    = %.4f N*m/A\n"
      "  eta   = %.3f\n  tau_f = %.4f N*m\n  La    = %.3g H (assumed), La/Ra = %.3g s\n"
      "  J_out = %.3g kg*m^2 (assumed)\n",
      p.Ra_ohm, p.Ke_V_s_per_rad, p.Kt_Nm_per_A(), p.efficiency, p.friction_torque_Nm, p.La_H,
      p.La_H / p.Ra_ohm, p.rotor_inertia_kgm2);
  std::printf("checks (tolerance %.0f%%):\n", kDatasheetConsistency * 100);
  for (const auto& c : m.checks)
    std::printf("  %-48s datasheet %8.4f  model %8.4f  (%+.1f%%)%s\n", c.quantity.c_str(),
                c.datasheet, c.model, 100 * c.relative_error, c.contradicts ? "  CONTRADICTS" : "");
  return 0;
}

}  // namespace

Command addMotorCommand(CLI::App& app) {
  CLI::App* motor =
      app.add_subcommand("motor", "derive motor parameters from a datasheet file and check it");
  motor->add_option("datasheet", args.datasheet, "motor datasheet YAML");
  return {motor, runMotor};
}

}  // namespace amr::cli
