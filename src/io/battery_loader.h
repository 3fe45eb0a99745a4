// The scenario's `battery:` and `mission:` sections and the battery preset files
// (urdf/batteries/*.yaml: per-cell datasheet figures and the pack's series/parallel counts).
#pragma once

#include <string>
#include <vector>

#include "battery/battery.h"
#include "config/run_config.h"

namespace amr {

class YamlMap;

// A preset file, its cells combined into the pack: OCV and cutoff × series, resistances
// × series / parallel, capacity × parallel.
BatteryParams loadBatteryFile(const std::string& path);
// The presets built into amrtwin, by name ("lifepo4_4s2p_a123", ...).
std::vector<std::string> batteryPresetNames();
std::string batteryPresetPath(const std::string& name);  // "" if none has that name

// `battery: ideal | PRESET` or `battery: {preset | file, overrides..., accepts_regeneration}`.
// Returns the file the model was read from ("" for the ideal battery).
std::string readBatterySection(const YamlMap& scenario, const std::string& scenario_file,
                               RunConfig& run);
// `mission: {repeat: N | until_empty, until_soc, dwell_s, standby_W, max_duration_s}`.
void readMissionSection(const YamlMap& scenario, RunConfig& run);

}  // namespace amr
