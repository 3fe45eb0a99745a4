// Number formatting shared by every CSV amrtwin writes: 10 significant digits, locale-free, so
// the same run gives the same bytes.
#pragma once

#include <cstdio>
#include <string>

namespace amr {

inline void appendNumber(std::string& line, double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.10g", x);
  if (!line.empty() && line.back() != '\n') line += ',';
  line += buf;
}

}  // namespace amr
