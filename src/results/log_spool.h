// Every row of a long run's log, in an anonymous temporary file (deleted when closed, and by the
// system if the process dies), so that memory does not grow with the run: rows go in as the run
// logs them and come back, byte for byte, in the same order.
#pragma once

#include <cstdio>
#include <memory>

#include "results/run_result.h"

namespace amr {

class LogSpool {
 public:
  LogSpool();  // throws std::runtime_error when no temporary file can be made
  void append(const LogRow& row);
  long size() const { return rows_; }
  // Reads from the first row again; next() gives the rows in order, false after the last.
  void rewind();
  bool next(LogRow& row);

 private:
  std::unique_ptr<std::FILE, int (*)(std::FILE*)> file_;
  long rows_ = 0;
};

}  // namespace amr
