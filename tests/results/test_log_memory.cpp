// A run's memory does not grow with its length beyond a bounded log: a long log keeps a bounded
// number of rows in memory and spools every row to a file, and timeseries.csv from the spool is
// the one from memory, byte for byte.
#include <catch2/catch.hpp>
#include <sstream>

#include "io/timeseries_csv.h"
#include "loop/analytic_backend.h"
#include "results/log_spool.h"
#include "scenario/scenario.h"

using namespace amr;

namespace {
const std::string kSharp = AMRTWIN_SOURCE_DIR "/worlds/square_sharp_corners.yaml";
// [bytes] The compared CSVs hold a whole log (thousands of rows), not two empty files.
constexpr size_t kWholeLog_bytes = 100000;

// The sharp square's route driven `laps` times over, logged every step.
RunConfig lapsLoggedEveryStep(int laps) {
  Scenario sc = loadScenario(kSharp);
  const auto lap = sc.route.waypoints_m;
  for (int k = 1; k < laps; ++k)
    sc.route.waypoints_m.insert(sc.route.waypoints_m.end(), lap.begin() + 1, lap.end());
  RunConfig cfg = sc.run;
  cfg.profile = buildProfile(sc.route, sc.limits);
  cfg.log_interval_s = cfg.dt_s;
  return cfg;
}

std::string csvOf(const BackendResult& r) {
  std::ostringstream s;
  writeTimeseriesCsv(s, {r});
  return s.str();
}
}  // namespace

TEST_CASE("a long run keeps at most max_kept_log_rows in memory, whatever its length") {
  size_t previous_rows = 0;
  for (int laps : {2, 4, 8}) {  // ~37.6 s, 2x and 4x that: 37 600 to 150 000 logged rows
    const RunConfig cfg = lapsLoggedEveryStep(laps);
    const BackendResult r = runAnalytic(cfg);
    REQUIRE(r.full_log);
    const size_t rows = static_cast<size_t>(r.full_log->size());
    CHECK(rows == static_cast<size_t>(std::lround(cfg.profile.duration() / cfg.dt_s)));
    CHECK(rows > previous_rows);
    CHECK(r.log.size() <= static_cast<size_t>(cfg.max_kept_log_rows));
    CHECK(r.log.size() > static_cast<size_t>(cfg.max_kept_log_rows) / 2);
    CHECK(r.log.back().t_s <= r.duration_s);
    previous_rows = rows;
  }
}

TEST_CASE("timeseries from the spool equals timeseries from memory, byte for byte") {
  RunConfig cfg = loadScenario(kSharp).run;
  const BackendResult in_memory = runAnalytic(cfg);
  REQUIRE_FALSE(in_memory.full_log);
  cfg.max_kept_log_rows = 100;
  const BackendResult spooled = runAnalytic(cfg);
  REQUIRE(spooled.full_log);
  CHECK(spooled.log.size() <= static_cast<size_t>(cfg.max_kept_log_rows));
  CHECK(spooled.full_log->size() == static_cast<long>(in_memory.log.size()));
  const std::string a = csvOf(in_memory), b = csvOf(spooled);
  CHECK(a.size() > kWholeLog_bytes);
  CHECK(a == b);
  CHECK(csvOf(spooled) == b);  // the spool reads again from its start
}
