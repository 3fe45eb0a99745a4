// A sweep's CSV as a table: read back for merging shards and for the chart.
#pragma once

#include <string>
#include <vector>

namespace amr {

struct SweepTable {
  std::vector<std::string> columns;
  std::vector<std::vector<double>> rows;  // sorted by case

  int column(const std::string& name) const;  // -1 if absent
  std::vector<std::string> backends() const;  // prefixes of the "<backend>.Wh_per_m" columns
  std::vector<std::string> axes() const;      // the swept parameters' columns
};

// Throws InputError with the file and line of anything malformed.
SweepTable parseSweepCsv(const std::string& text, const std::string& source);
// Concatenates shards: same columns, no case twice; throws InputError naming the offending file.
SweepTable mergeSweeps(const std::vector<std::pair<std::string, SweepTable>>& shards);
std::string sweepTableCsv(const SweepTable& t);

// The case with the lowest Wh per metre for a backend, among those without motor saturation
// (-1 if none).
int optimumRow(const SweepTable& t, const std::string& backend);

}  // namespace amr
