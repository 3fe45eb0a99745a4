#include "cli/inverse_command.h"

#include <cstdio>
#include <iostream>
#include <string>

#include "cli/run_verdicts.h"
#include "io/profile_csv.h"
#include "output/output_file.h"
#include "report/summary_json.h"
#include "scenario/scenario.h"
#include "sizing/inverse_run.h"

namespace amr::cli {
namespace {

struct InverseArgs {
  std::string profile, out = "inverse.csv", scenario = kDefaultScenario, variant = "paper";
  bool overwrite = false, strict = false;
};
InverseArgs args;

// A profile the driver cannot supply: a warning on the terminal for each limit it passes (the
// figures are the ideal drive's, which the motors would not give), --strict's exit status as
// `run`'s for a saturated motor.
int reportSupply(const InverseTotals& t, bool strict) {
  char b[2][320];
  int n = 0;
  if (!t.within_supply)
    std::snprintf(b[n++], sizeof b[0],
                  "a motor needs %.3g V at its peak, beyond the %.3g V supply: the motors cannot "
                  "drive this profile (the figures are those of an ideal supply)",
                  t.peak_motor_voltage_V, t.supply_V);
  if (!t.within_current_limit)
    std::snprintf(b[n++], sizeof b[0],
                  "a motor needs %.3g A at its peak, beyond the driver's %.3g A current limit: the "
                  "motors cannot drive this profile",
                  t.peak_motor_current_A, t.current_limit_A);
  for (int k = 0; k < n; ++k) std::fprintf(stderr, "warning: inverse: %s\n", b[k]);
  if (n == 0) return 0;
  std::fprintf(stderr, "%d warning(s): the profile is beyond the drive%s\n", n,
               strict ? " (--strict: exit status 3)" : "");
  return strict ? kExitRunFailedStrict : 0;
}

int runInverse(const std::string& command) {
  const InverseArgs& a = args;
  const Scenario sc = loadScenario(a.scenario);
  OutputTarget target{a.out, inputFiles(sc), command};
  target.inputs.push_back(a.profile);
  OutputFile file(target, {inverseCsvHeader(), a.overwrite});  // checked before the work
  file.write(inverseCsvHeader() + "\n");
  InverseStream block(lumpedAnalytic(sc.run, variantNamed(a.variant)), sc.run.motor, sc.run.driver,
                      sc.run.drive, sc.run.paper_torque_constant_Nm_per_A,
                      [&](const InverseRow& r) { file.write(inverseCsvLine(r)); });
  // Streamed: a row is read, computed and written while the next is read; none is held.
  streamProfileCsv(a.profile, [&](double t, double v, double w) { block.addSampled(t, v, w); });
  const InverseTotals totals = block.finish();
  file.commit();
  std::cout << inverseTotalsJson(totals).dump(2) << "\n";
  return reportSupply(totals, a.strict);
}

}  // namespace

Command addInverseCommand(CLI::App& app) {
  InverseArgs& a = args;
  CLI::App* inv = app.add_subcommand(
      "inverse", "wheel torques, currents and voltages for a profile CSV (t,v,w)");
  inv->add_option("profile", a.profile, "profile CSV with header t,v,w")->required();
  inv->add_option("--out", a.out, "output CSV");
  inv->add_flag("--overwrite", a.overwrite,
                "replace --out even if it is a file amrtwin did not write");
  inv->add_flag(
      "--strict", a.strict,
      "exit status 3 when a motor needs more voltage than the supply or more current than "
      "the driver's limit");
  inv->add_option("--scenario", a.scenario, "scenario whose robot, motor and floor to use");
  inv->add_option("--variant", a.variant, "paper (eqs 16-21 as written) or extended")
      ->check(CLI::IsMember({"paper", "extended"}));
  return {inv, runInverse};
}

}  // namespace amr::cli
