#include "output/staging_names.h"

#include <signal.h>
#include <unistd.h>

#include <cerrno>
#include <stdexcept>

namespace amr {

namespace fs = std::filesystem;

namespace {
std::string prefix(const fs::path& dest, const std::string& tag) {
  return "." + dest.filename().string() + ".amrtwin-" + tag + "-";
}
// Called before this process makes its own siblings: one with its pid was left by a process of the
// same pid in another pid namespace (a container), which has ended.
bool processRuns(long pid) {
  return pid != ::getpid() && (::kill(static_cast<pid_t>(pid), 0) == 0 || errno == EPERM);
}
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
    if (digits.empty() || digits.size() > 9 ||
        digits.find_first_not_of("0123456789") != std::string::npos)
      continue;
    if (!processRuns(std::stol(digits))) out.push_back(it->path());
  }
  return out;
}

std::vector<fs::path> createFolders(const fs::path& folder) {
  std::vector<fs::path> missing;
  std::error_code ec;
  for (fs::path p = folder; !p.empty() && !fs::exists(fs::symlink_status(p, ec));
       p = p.parent_path()) {
    missing.insert(missing.begin(), p);
    if (p == p.root_path()) break;
  }
  std::vector<fs::path> created;
  for (const auto& p : missing) {
    const bool made = fs::create_directory(p, ec);
    // Not made, yet a folder now: another run made it at the same moment (the shards of a job
    // array starting together under one missing folder). Taken, and not ours to remove.
    if (!ec && !made && fs::is_directory(fs::symlink_status(p, ec))) continue;
    if (!made || ec) {
      removeEmptyFolders(created);
      throw std::runtime_error("cannot create the folder '" + p.string() +
                               "': " + (ec ? ec.message() : "something else is there"));
    }
    created.push_back(p);
  }
  return created;
}

void removeEmptyFolders(const std::vector<fs::path>& created) {
  std::error_code ec;
  for (auto it = created.rbegin(); it != created.rend(); ++it)
    fs::remove(*it, ec);  // only if empty
}

}  // namespace amr
