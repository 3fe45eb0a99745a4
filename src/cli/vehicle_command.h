// `amrtwin vehicle`: the scenario's robot as VDA 5050 2.0 vehicles on an MQTT broker
// (vehicle/vehicle.h), their twins stepped in real time or time_scale times faster.
#pragma once

#include <CLI/CLI.hpp>

namespace amr::cli {

// Registers the subcommand on `app`; run it with vehicleCommand when it was given.
CLI::App* addVehicleCommand(CLI::App& app);
int vehicleCommand();

}  // namespace amr::cli
