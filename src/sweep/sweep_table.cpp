#include "sweep/sweep_table.h"

#include <algorithm>
#include <cinttypes>
#include <cmath>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>

#include "common/input_error.h"
#include "io/csv_format.h"
#include "io/embedded.h"

namespace amr {

namespace {
const std::string kSuffix = ".Wh_per_m";
const std::string kManifestFormat = "amrtwin sweep shard 1";
// The registry entry of a choice column (battery.preset): its cells are names; nullptr for the
// rest.
const ParamEntry* choiceColumn(const std::string& column) {
  const ParamEntry* p = findParam(column);
  return p && p->name == column && p->kind == ParamKind::Choice ? p : nullptr;
}

std::string fnv1a64(const std::string& text) {
  uint64_t h = 14695981039346656037ull;
  for (unsigned char c : text) h = (h ^ c) * 1099511628211ull;
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016" PRIx64, h);
  return hex;
}

// The run did not reach the end asked of it: its end pose missed the goal, its analytic plant drove
// what the floor cannot carry (a real robot's wheels slip), or its battery stopped
// it before the drives asked were done (a warning; an until-empty shift's emptying is a note) or
// before it completed one (its Wh per metre of a part-mission ranks nothing).
bool goalMissed(const BackendResult& r) {
  if (r.battery.present && r.battery.missions_completed < 1) return true;
  return std::any_of(r.warnings.begin(), r.warnings.end(), [](const RunWarning& w) {
    return w.kind == "goal_missed" || w.kind == "battery_empty" || w.kind == "traction_exceeded";
  });
}

std::string caseList(const std::vector<int>& cases) {
  std::string s;
  for (size_t i = 0; i < cases.size() && i < 10; ++i)
    s += (i ? ", " : "") + std::to_string(cases[i]);
  return cases.size() > 10 ? s + ", ... (" + std::to_string(cases.size()) + " cases)" : s;
}
}  // namespace

int SweepTable::column(const std::string& name) const {
  const auto it = std::find(columns.begin(), columns.end(), name);
  return it == columns.end() ? -1 : static_cast<int>(it - columns.begin());
}

std::vector<std::string> SweepTable::backends() const {
  std::vector<std::string> out;
  for (const auto& c : columns)
    if (c.size() > kSuffix.size() &&
        c.compare(c.size() - kSuffix.size(), kSuffix.size(), kSuffix) == 0)
      out.push_back(c.substr(0, c.size() - kSuffix.size()));
  return out;
}

std::vector<std::string> SweepTable::axes() const {
  std::vector<std::string> out;
  for (size_t i = 1; i < columns.size() && columns[i] != "path_length_m"; ++i)
    out.push_back(columns[i]);
  return out;
}

SweepTable sweepTable(const std::vector<SweepAxis>& axes, const std::vector<SweepRow>& rows,
                      const SweepLayout* layout) {
  SweepTable t;
  t.columns = {"case"};
  for (const auto& a : axes) t.columns.push_back(a.param->name);
  t.columns.push_back("path_length_m");
  SweepLayout from_rows;
  if (!rows.empty()) {
    for (const auto& r : rows.front().results) from_rows.backends.push_back(r.backend);
    from_rows.battery =
        !rows.front().results.empty() && rows.front().results.front().battery.present;
  }
  const SweepLayout& l = layout ? *layout : from_rows;
  if (!rows.empty() && (l.backends != from_rows.backends || l.battery != from_rows.battery))
    throw std::logic_error("sweepTable: the cases ran other backends than the layout names");
  const bool battery = l.battery;
  for (const std::string& backend : l.backends) {
    for (const char* col : {"duration_s", "distance_m", "charge_Ah", "energy_Wh", "Wh_per_m",
                            "peak_motor_current_A", "saturated", "goal_missed"})
      t.columns.push_back(backend + "." + col);
    if (battery)
      for (const char* col : {"missions", "soc_end", "min_voltage_V", "emptied"})
        t.columns.push_back(backend + "." + col);
  }
  for (const auto& row : rows) {
    std::vector<double> cells{static_cast<double>(row.c.index)};
    cells.insert(cells.end(), row.c.values.begin(), row.c.values.end());
    cells.push_back(row.path_length_m);
    for (const auto& r : row.results) {
      // Over several missions the energy is per metre driven, not per metre of one mission.
      const double metres = battery ? r.distance_m : row.path_length_m;
      cells.insert(cells.end(), {r.duration_s, r.distance_m, r.charge_Ah, r.energy_Wh,
                                 r.energy_Wh / metres, r.peak_motor_current_A,
                                 r.saturation.empty() ? 0.0 : 1.0, goalMissed(r) ? 1.0 : 0.0});
      if (battery)
        cells.insert(cells.end(),
                     {static_cast<double>(r.battery.missions_completed), r.battery.soc_end,
                      r.battery.min_voltage_V, r.battery.emptied ? 1.0 : 0.0});
    }
    for (double& x : cells) x = csvRounded(x);  // a preset's index is an integer: kept
    t.rows.push_back(std::move(cells));
  }
  std::sort(t.rows.begin(), t.rows.end());
  return t;
}

SweepTable parseSweepCsv(const std::string& text, const std::string& source) {
  SweepTable t;
  std::istringstream in(text);
  std::string line;
  if (!text.empty() && text.back() != '\n')
    throw InputError({source, static_cast<int>(std::count(text.begin(), text.end(), '\n')) + 1, ""},
                     "a complete file, every line ending in a newline", "a last line cut short");
  int n = 0;
  while (std::getline(in, line)) {
    ++n;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty()) continue;
    if (t.columns.empty()) {
      t.columns = splitCsvLine(line);
      if (t.columns.empty() || t.columns[0] != "case" || t.column("path_length_m") < 0)
        throw InputError({source, n, "header"},
                         "a sweep CSV written by amrtwin sweep (case,...,path_length_m,...)");
      continue;
    }
    const auto cells = splitCsvLine(line);
    if (cells.size() != t.columns.size())
      throw InputError({source, n, ""}, std::to_string(t.columns.size()) + " values",
                       std::to_string(cells.size()));
    std::vector<double> row;
    for (size_t c = 0; c < cells.size(); ++c) {
      if (const ParamEntry* p = choiceColumn(t.columns[c])) {  // a name, held as its index
        try {
          row.push_back(choiceIndex(*p, cells[c]));
        } catch (const std::invalid_argument& e) {
          throw InputError({source, n, t.columns[c]}, "one of its choices", e.what());
        }
        continue;
      }
      char* end = nullptr;
      const double x = std::strtod(cells[c].c_str(), &end);
      if (cells[c].empty() || *end != '\0' || !std::isfinite(x))
        throw InputError({source, n, t.columns[c]}, "a finite number", "'" + cells[c] + "'");
      row.push_back(x);
    }
    t.rows.push_back(row);
  }
  if (t.columns.empty())
    throw InputError({source, 1, "header"}, "a sweep CSV header", "an empty file");
  std::sort(t.rows.begin(), t.rows.end());
  return t;
}

SweepTable mergeSweeps(const std::vector<std::pair<std::string, SweepTable>>& shards) {
  SweepTable out;
  std::set<double> seen;
  for (const auto& [file, t] : shards) {
    if (out.columns.empty()) out.columns = t.columns;
    if (t.columns != out.columns)
      throw InputError({file, 1, "header"}, "the same columns as '" + shards.front().first + "'");
    for (const auto& r : t.rows) {
      if (!seen.insert(r[0]).second)
        throw InputError({file, 0, "case"}, "each case in one shard only",
                         "case " + std::to_string(static_cast<int>(r[0])) + " again");
      out.rows.push_back(r);
    }
  }
  std::sort(out.rows.begin(), out.rows.end());
  return out;
}

std::string sweepTableCsv(const SweepTable& t) {
  std::string s;
  for (size_t i = 0; i < t.columns.size(); ++i) s += (i ? "," : "") + t.columns[i];
  s += "\n";
  for (const auto& r : t.rows) {
    std::string line;
    for (size_t c = 0; c < r.size(); ++c)
      if (const ParamEntry* p = choiceColumn(t.columns[c]))
        line += "," + axisValueText(*p, r[c]);
      else
        appendNumber(line, r[c]);
    s += line + "\n";
  }
  return s;
}

ShardManifest shardManifest(const Scenario& base, const std::vector<SweepAxis>& axes, int k, int n,
                            const SweepTable& shard) {
  ShardManifest m;
  m.k = k;
  for (const auto& r : shard.rows) m.cases.push_back(static_cast<int>(r[0]));
  size_t total = 1;
  nlohmann::json params = nlohmann::json::array();
  for (const auto& ax : axes) {
    params.push_back({{"name", ax.param->name}, {"values", ax.values}});
    total *= ax.values.size();
  }
  // The version is part of the sweep: shards of two amrtwin versions may not be merged.
  m.sweep = {{"parameters", params},
             {"columns", shard.columns},
             {"shards", n},
             {"cases", total},
             {"amrtwin_version", AMRTWIN_VERSION}};
  for (const auto& [role, path] : {std::pair<std::string, std::string>{"scenario", base.source},
                                   {"urdf", base.urdf_path},
                                   {"motor", base.motor_path}}) {
    m.files[role] = path;
    m.sweep[role + "_fnv1a64"] = fnv1a64(readText(path).text);
  }
  return m;
}

nlohmann::json manifestJson(const ShardManifest& m) {
  return {{"format", kManifestFormat},
          {"shard", m.k},
          {"cases", m.cases},
          {"files", m.files},
          {"sweep", m.sweep}};
}

ShardManifest parseShardManifest(const std::string& text, const std::string& source) {
  ShardManifest m;
  m.source = source;
  try {
    const auto j = nlohmann::json::parse(text);
    if (j.at("format") != kManifestFormat)
      throw std::invalid_argument("format " + j.at("format").dump());
    m.k = j.at("shard").get<int>();
    m.cases = j.at("cases").get<std::vector<int>>();
    m.files = j.at("files");
    m.sweep = j.at("sweep");
    const int n = m.sweep.at("shards").get<int>();
    m.sweep.at("columns").get<std::vector<std::string>>();  // the types checkShards relies on
    if (m.k < 1 || m.k > n || m.sweep.at("cases").get<int>() < 1)
      throw std::invalid_argument("shard " + std::to_string(m.k) + " of " + std::to_string(n));
  } catch (const std::exception& e) {
    throw InputError({source, 0, ""},
                     "a shard.json written by amrtwin sweep --shard (" + kManifestFormat + ")",
                     e.what());
  }
  return m;
}

void checkShards(const std::vector<std::pair<std::string, SweepTable>>& csvs,
                 const std::vector<ShardManifest>& manifests) {
  const ShardManifest& first = manifests.front();
  std::map<int, std::string> holder;  // case -> the CSV that has it
  for (size_t i = 0; i < csvs.size(); ++i) {
    const auto& [file, t] = csvs[i];
    const ShardManifest& m = manifests[i];
    for (const auto& [key, value] : first.sweep.items())
      if (m.sweep.value(key, nlohmann::json()) != value)
        throw InputError(
            {m.source, 0, "sweep." + key},
            "the sweep of '" + first.source + "' (" + value.dump() + ")",
            m.sweep.value(key, nlohmann::json()).dump() + ": a shard of a different sweep");
    std::vector<int> cases;
    for (const auto& r : t.rows) cases.push_back(static_cast<int>(r[0]));
    if (t.columns != m.sweep.at("columns").get<std::vector<std::string>>())
      throw InputError({file, 1, "header"}, "the columns that '" + m.source + "' lists",
                       "a different header");
    if (cases != m.cases)
      throw InputError({file, 0, "case"},
                       "the cases that '" + m.source + "' lists (" + caseList(m.cases) + ")",
                       caseList(cases));
    // Each row's parameter values are its case's point of the grid (first axis slowest).
    const auto& params = m.sweep.at("parameters");
    for (size_t row = 0; row < t.rows.size(); ++row) {
      size_t rest = static_cast<size_t>(cases[row]);
      for (size_t a = params.size(); a-- > 0;) {
        const auto values = params[a].at("values").get<std::vector<double>>();
        const double want = values.at(rest % values.size());
        rest /= values.size();
        const double got = t.rows[row].at(1 + a);
        // Not a capture of t: C++17 lambdas cannot capture a structured binding.
        const ParamEntry* choice = choiceColumn(t.columns.at(1 + a));
        const auto text = [choice](double x) {
          return choice ? axisValueText(*choice, x) : showNumber(x);
        };
        if (std::abs(got - want) > 1e-9 * std::max(1e-300, std::abs(want)))  // 10 digits in CSV
          throw InputError({file, static_cast<int>(row) + 2, t.columns.at(1 + a)},
                           "case " + std::to_string(cases[row]) + "'s value in '" + m.source +
                               "' (" + text(want) + ")",
                           text(got));
      }
    }
    for (int c : cases)
      if (!holder.emplace(c, file).second)
        throw InputError({file, 0, "case"}, "each case in one shard only",
                         "case " + std::to_string(c) + " in '" + holder[c] + "' too (shard " +
                             std::to_string(m.k) + " of " + first.sweep.at("shards").dump() +
                             " given twice?)");
  }
  std::vector<int> missing;
  const int total = first.sweep.at("cases").get<int>();
  for (int c = 0; c < total; ++c)
    if (!holder.count(c)) missing.push_back(c);
  if (!missing.empty()) {
    std::string given;
    for (size_t i = 0; i < csvs.size(); ++i)
      given += (i ? ", " : "") + std::to_string(manifests[i].k) + " (" + csvs[i].first + ")";
    throw InputError({first.source, 0, "cases"},
                     "all " + std::to_string(total) + " cases of the sweep",
                     "no shard with case " + caseList(missing) + " (shards given: " + given +
                         " of " + first.sweep.at("shards").dump() + ")");
  }
}

namespace {
// The valid rows (no saturation, goal reached) of a backend, lowest Wh per metre first.
std::vector<int> rankedRows(const SweepTable& t, const std::string& backend) {
  const int wh = t.column(backend + kSuffix), sat = t.column(backend + ".saturated"),
            missed = t.column(backend + ".goal_missed");
  std::vector<int> rows;
  for (size_t i = 0; i < t.rows.size(); ++i)
    if (!(sat >= 0 && t.rows[i][sat] != 0) && !(missed >= 0 && t.rows[i][missed] != 0))
      rows.push_back(static_cast<int>(i));
  std::stable_sort(rows.begin(), rows.end(),
                   [&](int a, int b) { return t.rows[a][wh] < t.rows[b][wh]; });
  return rows;
}
}  // namespace

int optimumRow(const SweepTable& t, const std::string& backend) {
  const auto rows = rankedRows(t, backend);
  return rows.empty() ? -1 : rows.front();
}

OptimumMargin optimumMargin(const SweepTable& t, const std::string& backend) {
  OptimumMargin m;
  const auto rows = rankedRows(t, backend);
  if (rows.empty()) return m;
  m.best = rows[0];
  if (rows.size() < 2) return m;
  m.runner_up = rows[1];
  const int wh = t.column(backend + kSuffix);
  m.lead_Wh_per_m = t.rows[m.runner_up][wh] - t.rows[m.best][wh];
  const int model = t.column("analytic:extended" + kSuffix),
            physics = t.column("physics" + kSuffix);
  m.compared = model >= 0 && physics >= 0;
  if (m.compared)
    for (int r : {m.best, m.runner_up})
      m.spread_Wh_per_m =
          std::max(m.spread_Wh_per_m, std::abs(t.rows[r][model] - t.rows[r][physics]));
  m.within_noise = m.compared && m.lead_Wh_per_m < m.spread_Wh_per_m;
  return m;
}

}  // namespace amr
