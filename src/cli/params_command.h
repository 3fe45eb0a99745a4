// `amrtwin params`: a scenario's resolved parameters as JSON, or (--list) the parameter registry:
// every scenario key with its unit, default and range, as text, JSON or docs/scenarios.md's table.
#pragma once

#include "cli/command.h"

namespace amr::cli {

// Registers `amrtwin params` on `app`; the Command runs it.
Command addParamsCommand(CLI::App& app);

}  // namespace amr::cli
