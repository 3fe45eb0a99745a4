#include "sweep/sweep_table.h"

#include <algorithm>
#include <cmath>
#include <set>
#include <sstream>

#include "common/input_error.h"
#include "io/csv_format.h"

namespace amr {

namespace {
const std::string kSuffix = ".Wh_per_m";
}  // namespace

int SweepTable::column(const std::string& name) const {
  const auto it = std::find(columns.begin(), columns.end(), name);
  return it == columns.end() ? -1 : static_cast<int>(it - columns.begin());
}

std::vector<std::string> SweepTable::backends() const {
  std::vector<std::string> out;
  for (const auto& c : columns)
    if (c.size() > kSuffix.size() && c.compare(c.size() - kSuffix.size(), kSuffix.size(), kSuffix) == 0)
      out.push_back(c.substr(0, c.size() - kSuffix.size()));
  return out;
}

std::vector<std::string> SweepTable::axes() const {
  std::vector<std::string> out;
  for (size_t i = 1; i < columns.size() && columns[i] != "path_length_m"; ++i) out.push_back(columns[i]);
  return out;
}

SweepTable parseSweepCsv(const std::string& text, const std::string& source) {
  SweepTable t;
  std::istringstream in(text);
  std::string line;
  int n = 0;
  while (std::getline(in, line)) {
    ++n;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty()) continue;
    if (t.columns.empty()) {
      t.columns = splitCsvLine(line);
      if (t.columns.empty() || t.columns[0] != "case" || t.column("path_length_m") < 0)
        throw InputError({source, n, "header"}, "a sweep CSV written by amrtwin sweep (case,...,path_length_m,...)");
      continue;
    }
    const auto cells = splitCsvLine(line);
    if (cells.size() != t.columns.size())
      throw InputError({source, n, ""}, std::to_string(t.columns.size()) + " values", std::to_string(cells.size()));
    std::vector<double> row;
    for (size_t c = 0; c < cells.size(); ++c) {
      char* end = nullptr;
      const double x = std::strtod(cells[c].c_str(), &end);
      if (cells[c].empty() || *end != '\0' || !std::isfinite(x))
        throw InputError({source, n, t.columns[c]}, "a finite number", "'" + cells[c] + "'");
      row.push_back(x);
    }
    t.rows.push_back(row);
  }
  if (t.columns.empty()) throw InputError({source, 1, "header"}, "a sweep CSV header", "an empty file");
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
        throw InputError({file, 0, "case"}, "each case in one shard only", "case " + std::to_string(static_cast<int>(r[0])) + " again");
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
    for (double x : r) appendNumber(line, x);
    s += line + "\n";
  }
  return s;
}

int optimumRow(const SweepTable& t, const std::string& backend) {
  const int wh = t.column(backend + kSuffix), sat = t.column(backend + ".saturated");
  int best = -1;
  for (size_t i = 0; i < t.rows.size(); ++i) {
    if (sat >= 0 && t.rows[i][sat] != 0) continue;
    if (best < 0 || t.rows[i][wh] < t.rows[best][wh]) best = static_cast<int>(i);
  }
  return best;
}

}  // namespace amr
