// Number formatting shared by every CSV amrtwin writes: 10 significant digits, locale-free, so
// the same run gives the same bytes.
#pragma once

#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <string>
#include <vector>

namespace amr {

// x with 10 significant digits, locale-free, into buf.
inline const char* formatCsvNumber(char (&buf)[32], double x) {
  std::snprintf(buf, sizeof buf, "%.10g", x);
  return buf;
}

inline void appendNumber(std::string& line, double x) {
  char buf[32];
  if (!line.empty() && line.back() != '\n') line += ',';
  line += formatCsvNumber(buf, x);
}

// x as a CSV holds it: the double its 10 digits read back as. A table kept in memory with its
// values rounded so is the table its CSV gives back, bit for bit (and writes the same bytes).
inline double csvRounded(double x) {
  char buf[32];
  return std::strtod(formatCsvNumber(buf, x), nullptr);
}

// The cells of one CSV line (no quoting: amrtwin's CSVs hold numbers and plain names), with
// surrounding blanks and a trailing carriage return removed; "a," gives {"a", ""}.
inline std::vector<std::string> splitCsvLine(const std::string& line) {
  std::vector<std::string> out;
  std::string cell;
  std::istringstream in(line);
  while (std::getline(in, cell, ',')) {
    const auto b = cell.find_first_not_of(" \t\r"), e = cell.find_last_not_of(" \t\r");
    out.push_back(b == std::string::npos ? "" : cell.substr(b, e - b + 1));
  }
  if (!line.empty() && line.back() == ',') out.push_back("");
  return out;
}

}  // namespace amr
