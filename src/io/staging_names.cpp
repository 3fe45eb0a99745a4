#include "io/staging_names.h"

#include <signal.h>
#include <unistd.h>

#include <cerrno>

namespace amr {

namespace fs = std::filesystem;

namespace {
std::string prefix(const fs::path& dest, const std::string& tag) {
  return "." + dest.filename().string() + ".amrtwin-" + tag + "-";
}
bool processRuns(long pid) { return pid == ::getpid() || ::kill(static_cast<pid_t>(pid), 0) == 0 || errno == EPERM; }
}  // namespace

fs::path siblingPath(const fs::path& dest, const std::string& tag) {
  return dest.parent_path() / (prefix(dest, tag) + std::to_string(::getpid()));
}

std::vector<fs::path> staleSiblings(const fs::path& dest, const std::string& tag) {
  std::vector<fs::path> out;
  const std::string pre = prefix(dest, tag);
  std::error_code ec;
  for (fs::directory_iterator it(dest.parent_path(), ec), end; !ec && it != end; it.increment(ec)) {
    const std::string name = it->path().filename().string();
    if (name.rfind(pre, 0) != 0) continue;
    const std::string digits = name.substr(pre.size());
    if (digits.empty() || digits.size() > 9 || digits.find_first_not_of("0123456789") != std::string::npos) continue;
    if (!processRuns(std::stol(digits))) out.push_back(it->path());
  }
  return out;
}

}  // namespace amr
