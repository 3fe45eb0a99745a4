#include "cli/sweep_output.h"

#include <cstdio>
#include <nlohmann/json.hpp>

#include "io/csv_format.h"
#include "output/output_dir.h"
#include "report/picture_support.h"
#include "report/sweep_chart.h"
#include "sweep/sweep.h"

namespace amr::cli {

void writeSweepOutputs(const SweepTable& t, const OutputTarget& target,
                       const std::string& manifest) {
  OutputDir out(target);
  writeTextFile(out.path("sweep.csv"), sweepTableCsv(t));
  if (!manifest.empty()) writeTextFile(out.path("shard.json"), manifest);
  nlohmann::json j;
  j["cases"] = t.rows.size();
  j["parameters"] = t.axes();
  // A case's point on the axes, as the reader knows each value.
  const auto point = [&](int row) {
    nlohmann::json o;
    for (const auto& ax : t.axes()) {
      const double v = t.rows[row][t.column(ax)];
      const ParamEntry* p = findParam(ax);
      o[ax] = p && p->kind == ParamKind::Choice ? nlohmann::json(axisValueText(*p, v))
                                                : nlohmann::json(v);
    }
    return o;
  };
  std::vector<std::string> notes;
  for (const auto& b : t.backends()) {
    const OptimumMargin m = optimumMargin(t, b);
    if (m.best < 0) {
      j["optimum"][b] = nullptr;  // every case saturated a motor or missed its goal
      continue;
    }
    nlohmann::json o = point(m.best);
    o["Wh_per_m"] = t.rows[m.best][t.column(b + ".Wh_per_m")];
    o["charge_Ah"] = t.rows[m.best][t.column(b + ".charge_Ah")];
    if (m.runner_up >= 0) {
      o["next_best"] = point(m.runner_up);
      o["lead_Wh_per_m"] = csvRounded(m.lead_Wh_per_m);
      o["models_disagree_Wh_per_m"] =
          m.compared ? nlohmann::json(csvRounded(m.spread_Wh_per_m)) : nlohmann::json(nullptr);
      o["within_noise"] = m.compared ? nlohmann::json(m.within_noise) : nlohmann::json(nullptr);
      if (m.within_noise)
        notes.push_back(b + "'s lowest case " + point(m.best).dump() + " leads the next, " +
                        point(m.runner_up).dump() + ", by " + showNumber(1e3 * m.lead_Wh_per_m) +
                        " mWh/m, less than the extended model and physics disagree there (" +
                        showNumber(1e3 * m.spread_Wh_per_m) +
                        " mWh/m): the sweep cannot tell the two apart");
    }
    j["optimum"][b] = o;
  }
  writeTextFile(out.path("sweep.json"), j.dump(2) + "\n");
  if constexpr (kPicturesBuilt) {
    writeSweepChart(out.path("sweep.png"), t);
    writeMissionsChart(out.path("sweep_missions.png"), t);
  } else
    std::fprintf(stderr, "amrtwin: note: %s: no sweep.png\n", kPicturesNotBuilt);
  out.commit();
  for (const auto& n : notes) std::fprintf(stderr, "amrtwin: note: %s\n", n.c_str());
  std::printf("%s\nwrote %s/ (sweep.csv, sweep.json%s%s)\n", j["optimum"].dump(2).c_str(),
              target.path.c_str(), kPicturesBuilt ? ", sweep.png" : "",
              manifest.empty() ? "" : ", shard.json");
}

std::string manifestPathOf(const std::string& csv) { return resolveRelative(csv, "shard.json"); }

}  // namespace amr::cli
