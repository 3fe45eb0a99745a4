// Writes a whole run folder: data (summary.json, timeseries.csv), pictures (snapshots, charts,
// videos) and report.html. It appears whole or not at all (OutputDir).
#pragma once

#include <cstdio>
#include <memory>
#include <vector>

#include "output/output_target.h"
#include "report/run_writer.h"
#include "scenario/picture_options.h"

namespace amr {

// The folder is written as the runs end: each scenario's video renders on the other cores while
// the caller runs the next scenario, the charts and snapshots when the last has run. Each
// scenario's `pictures` settings apply, with `pictures` from the command line over them. Progress
// lines go to `progress` (null: silent). The files do not depend on which thread drew what.
class RunFolderWriter {
 public:
  // `scenarios`: how many runs add() will be given (a folder each when more than one).
  RunFolderWriter(const OutputTarget& out_dir, const PictureOverrides& pictures, size_t scenarios,
                  std::FILE* progress);
  // Waits for the videos being drawn; the folder is written only by write().
  ~RunFolderWriter();
  RunFolderWriter(const RunFolderWriter&) = delete;
  RunFolderWriter& operator=(const RunFolderWriter&) = delete;

  // Keeps `run` (the reference, and runs()'s, stay valid) and starts its video on another core.
  const ScenarioRun& add(ScenarioRun run);
  const std::vector<ScenarioRun>& runs() const;
  // The data, charts, snapshots and report, the videos not yet started drawn on this thread too;
  // then, every video done, the folder committed. Rethrows a video's failure.
  void write();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace amr
