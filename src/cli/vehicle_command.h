// `amrtwin vehicle`: the scenario's robot as VDA 5050 2.0 vehicles on an MQTT broker
// (vehicle/vehicle.h), their twins stepped in real time or time_scale times faster.
#pragma once

#include "cli/command.h"

namespace amr::cli {

// Registers `amrtwin vehicle` on `app`; the Command runs it.
Command addVehicleCommand(CLI::App& app);

}  // namespace amr::cli
