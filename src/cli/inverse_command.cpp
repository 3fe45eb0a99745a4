#include "cli/inverse_command.h"

#include <iostream>
#include <string>

#include "io/profile_csv.h"
#include "output/output_file.h"
#include "report/summary_json.h"
#include "scenario/scenario.h"
#include "sizing/inverse_run.h"

namespace amr::cli {
namespace {

struct InverseArgs {
  std::string profile, out = "inverse.csv", scenario = kDefaultScenario, variant = "paper";
  bool overwrite = false;
};
InverseArgs args;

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
  return 0;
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
  inv->add_option("--scenario", a.scenario, "scenario whose robot, motor and floor to use");
  inv->add_option("--variant", a.variant, "paper (eqs 16-21 as written) or extended")
      ->check(CLI::IsMember({"paper", "extended"}));
  return {inv, runInverse};
}

}  // namespace amr::cli
