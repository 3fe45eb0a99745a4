// report.html: the comparison table, the charts and the snapshots of one or more scenarios, in
// one self-contained page (images by relative path, no scripts, no network).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "report/figures.h"
#include "report/replay_report.h"
#include "report/run_video.h"

namespace amr {

struct ReportSection {
  const ScenarioRun* run;
  std::vector<Figure> charts, snapshots;  // paths relative to the report's folder
  std::string paths_from;  // input paths are shown relative to it (summary_json.h: shownPath)
  std::optional<VideoFigure> video;  // paths relative to the report's folder
};

// The energy ledger of one scenario, a column per backend: the electrical input, every sink the
// residual subtracts (kLedgerSinks) and the residual, so the rows shown add up to it; with a
// battery, the cells' side above it (kBatterySinks) down to its own residual. One <table>.
std::string ledgerTable(const std::vector<BackendResult>& results);

std::string htmlReport(const std::string& title, const std::vector<ReportSection>& sections,
                       const std::vector<Figure>& comparison);

// report.html of `amrtwin replay`: the RMS errors of each row's twin (ideal differential drive
// first) over the log, the quantities compared and not, and the charts.
std::string replayReportHtml(const std::string& title, const std::vector<ReplayRow>& rows,
                             const std::vector<std::string>& compared,
                             const std::vector<std::string>& not_compared,
                             const std::vector<Figure>& charts,
                             const std::vector<std::string>& warnings = {});

}  // namespace amr
