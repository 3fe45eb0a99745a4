#include "cli/params_command.h"

#include <iostream>
#include <string>

#include "report/summary_json.h"
#include "scenario/param_registry.h"
#include "scenario/scenario.h"

namespace amr::cli {
namespace {

struct ParamsArgs {
  std::string scenario = kDefaultScenario;
  bool list = false, json = false, markdown = false;
};
ParamsArgs args;

int runParams(const std::string&) {
  const ParamsArgs& a = args;
  if (a.list || a.markdown)
    std::cout << (a.markdown ? paramTableMarkdown() : a.json ? paramTableJson() : paramTableText());
  else
    std::cout << paramsJson(loadScenario(a.scenario)).dump(2) << "\n";
  return 0;
}

}  // namespace

Command addParamsCommand(CLI::App& app) {
  ParamsArgs& a = args;
  CLI::App* params = app.add_subcommand(
      "params", "print the resolved parameters as JSON, or the table of scenario keys");
  params->add_option("--scenario", a.scenario, "scenario file");
  params->add_flag("--list", a.list,
                   "the parameter registry: every scenario key, its unit, default and range");
  params->add_flag("--json", a.json, "with --list: the registry as JSON, for tools");
  params->add_flag("--markdown", a.markdown,
                   "the registry as docs/scenarios.md's table (markdown)");
  return {params, runParams};
}

}  // namespace amr::cli
