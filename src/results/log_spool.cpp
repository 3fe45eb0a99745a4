#include "results/log_spool.h"

#include <cerrno>
#include <cstring>
#include <stdexcept>
#include <string>

namespace amr {

namespace {
[[noreturn]] void fail(const char* what) {
  throw std::runtime_error(std::string("log spool: cannot ") + what + " its temporary file (" +
                           std::strerror(errno) + ")");
}
}  // namespace

LogSpool::LogSpool() : file_(std::tmpfile(), &std::fclose) {
  if (!file_) fail("create");
}

void LogSpool::append(const LogRow& row) {
  if (std::fwrite(&row, sizeof row, 1, file_.get()) != 1) fail("write");
  ++rows_;
}

void LogSpool::rewind() {
  if (std::fflush(file_.get()) != 0 || std::fseek(file_.get(), 0, SEEK_SET) != 0) fail("read");
}

bool LogSpool::next(LogRow& row) {
  if (std::fread(&row, sizeof row, 1, file_.get()) == 1) return true;
  if (std::ferror(file_.get())) fail("read");
  return false;
}

}  // namespace amr
