// The pictures of a run: snapshots (OSMesa) and charts (PLplot), written into a run folder.
#pragma once

#include <string>
#include <vector>

#include "run/scenario_run.h"
#include "scenario/picture_options.h"

namespace amr {

struct Figure {
  std::string file;  // relative to the run folder
  std::string caption;
};

// Snapshots of one scenario: an overview from above and in perspective, and a perspective view
// at each event (start, every corner, end) and each extra time. `dir` is the folder to write in,
// `rel` the prefix of the returned relative paths.
std::vector<Figure> writeSnapshots(const ScenarioRun& run, const PictureOptions& opt,
                                   const std::string& dir, const std::string& rel);

// Charts of one scenario: XY paths, battery current, wheel torques (analytic against physics),
// the energy ledger.
std::vector<Figure> writeScenarioCharts(const ScenarioRun& run, const std::string& dir,
                                        const std::string& rel);

// Charts across scenarios: battery current and cumulative charge of every experiment overlaid
// (the paper's Figs. 4 and 7 with real currents), for the physics backend or the first present.
std::vector<Figure> writeComparisonCharts(const std::vector<ScenarioRun>& runs,
                                          const std::string& dir);

}  // namespace amr
