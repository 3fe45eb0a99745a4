#include "output/output_target.h"

#include <pwd.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "common/input_error.h"
#include "io/embedded.h"
#include "output/result_marker.h"

namespace amr {

namespace fs = std::filesystem;

namespace {

[[noreturn]] void refuse(const OutputTarget& t, const std::string& expected,
                         const std::string& got) {
  throw InputError({t.path, 0, "--out"}, expected, got + "; nothing was written or removed");
}

// The absolute path with every existing part's links resolved (the destination may not exist).
fs::path resolved(const fs::path& p) {
  std::error_code ec;
  fs::path r = fs::weakly_canonical(fs::absolute(p), ec);
  return ec ? fs::absolute(p).lexically_normal() : r;
}

// One file or folder under two names (links, bind mounts, hard links): the same device and inode.
bool same(const fs::path& a, const fs::path& b) {
  std::error_code ec;
  return fs::equivalent(a, b, ec) && !ec;
}

// Whether `inner` is `folder` or lies below it, by path or by identity of one of its folders.
bool holds(const fs::path& folder, const fs::path& inner) {
  for (fs::path p = resolved(inner);; p = p.parent_path()) {
    if (p == folder || same(p, folder)) return true;
    if (p == p.root_path() || p.empty()) return false;
  }
}

std::vector<fs::path> homeFolders() {
  std::vector<fs::path> out;
  if (const char* h = std::getenv("HOME"); h && *h) out.push_back(resolved(h));
  if (const passwd* pw = ::getpwuid(::getuid()); pw && pw->pw_dir && *pw->pw_dir)
    out.push_back(resolved(pw->pw_dir));
  return out;
}

// The user-given path, without a trailing separator.
fs::path destinationOf(const OutputTarget& t) {
  if (t.path.empty()) refuse(t, "a path", "an empty one");
  fs::path p = fs::absolute(t.path).lexically_normal();
  if (p.filename().empty()) p = p.parent_path();
  return p;
}

// Checks shared by folders and files: links, the inputs and the first existing ancestor.
void checkCommon(const OutputTarget& t, const fs::path& dest, bool folder) {
  std::error_code ec;
  if (fs::is_symlink(fs::symlink_status(dest, ec)))
    refuse(t, "a path that is not a symbolic link",
           "a link to '" + fs::read_symlink(dest, ec).string() + "'");
  const fs::path real = resolved(dest);
  for (const auto& in : t.inputs) {
    if (in.rfind(kEmbeddedPrefix, 0) == 0) continue;
    if (resolved(in) == real || same(in, dest))
      refuse(t,
             folder ? "a folder, not one of the command's inputs" : "a file that is not an input",
             "the input '" + in + "' itself");
    if (folder && holds(dest, in))
      refuse(t, "a folder that holds none of the command's inputs",
             "a folder holding the input '" + in + "'");
  }
  fs::path up = dest.parent_path();
  while (!fs::exists(fs::status(up, ec)) && up != up.root_path()) up = up.parent_path();
  if (!fs::is_directory(fs::status(up, ec)))
    refuse(t, "a path below folders", "'" + up.string() + "', which is not a folder");
}

// /proc/self/mountinfo escapes blanks and backslashes in octal (\040).
std::string unescapeMountPath(const std::string& s) {
  std::string out;
  for (size_t i = 0; i < s.size(); ++i) {
    if (s[i] == '\\' && i + 3 < s.size() && s.find_first_not_of("01234567", i + 1) >= i + 4) {
      out += static_cast<char>(std::stoi(s.substr(i + 1, 3), nullptr, 8));
      i += 3;
    } else {
      out += s[i];
    }
  }
  return out;
}

// A mount point cannot be renamed: another device below it, or a bind mount of the same device.
bool isMountPoint(const fs::path& p) {
  struct stat self {
  }, parent{};
  if (::stat(p.c_str(), &self) == 0 && ::stat(p.parent_path().c_str(), &parent) == 0 &&
      self.st_dev != parent.st_dev)
    return true;
  std::ifstream info("/proc/self/mountinfo");
  const std::string real = resolved(p).string();
  for (std::string line; std::getline(info, line);) {
    std::istringstream fields(line);
    std::string id, parent_id, devno, root, mount_point;
    if (fields >> id >> parent_id >> devno >> root >> mount_point &&
        unescapeMountPath(mount_point) == real)
      return true;
  }
  return false;
}

}  // namespace

void checkFolderTarget(const OutputTarget& t) {
  const fs::path dest = destinationOf(t);
  const fs::path real = resolved(dest);
  if (real == real.root_path() || same(real, "/"))
    refuse(t, "a folder below the root", "the root folder");
  for (const auto& home : homeFolders())
    if (real == home || same(real, home))
      refuse(t, "a folder below your home folder", "the home folder itself");
  std::error_code ec;
  const fs::path cwd = resolved(fs::current_path(ec));
  if (!ec && holds(dest, cwd))
    refuse(t, "a folder that is not the current folder and does not contain it",
           real == cwd || same(real, cwd) ? "the current folder"
                                          : "a folder containing the current folder");
  checkCommon(t, dest, true);
  const fs::file_status st = fs::symlink_status(dest, ec);
  if (!fs::exists(st)) return;
  if (!fs::is_directory(st)) refuse(t, "a folder", "an existing file");
  if (isMountPoint(dest)) refuse(t, "a folder that is not a mount point", "a mount point");
  if (fs::is_empty(dest, ec) && !ec) return;
  const auto marker = readMarker(dest);
  if (!marker || marker->kind != ResultMarker::Kind::Result)
    refuse(t,
           "an empty folder or an earlier amrtwin result (a folder with a " +
               std::string(kMarkerFile) + " file)",
           "a folder amrtwin did not write");
  std::vector<std::string> foreign;
  try {
    foreign = foreignEntries(dest, *marker);
  } catch (const fs::filesystem_error& e) {
    refuse(t, "an earlier amrtwin result that can be read in full",
           e.code().message() + " in '" + (e.path1().empty() ? dest : e.path1()).string() + "'");
  }
  if (!foreign.empty()) {
    std::string first = foreign.front();
    const char tag = first.back();
    const bool odd = tag == '@', edited = tag == '!';  // a link or special file; a changed file
    if (odd || edited) first.pop_back();
    refuse(t, "an earlier amrtwin result holding only what amrtwin wrote, as it wrote it",
           std::to_string(foreign.size()) + " entr" + (foreign.size() == 1 ? "y" : "ies") +
               " amrtwin did not write, e.g. '" + (dest / first).string() + "'" +
               (odd      ? " (a symbolic link or special file)"
                : edited ? " (a file amrtwin wrote, edited since)"
                         : ""));
  }
}

void checkFileTarget(const OutputTarget& t, const FileTargetRules& rules) {
  if (!t.path.empty() && t.path.back() == '/')
    refuse(t, "a file path", "a folder path (it ends in '/')");
  const fs::path dest = destinationOf(t);
  checkCommon(t, dest, false);
  std::error_code ec;
  // The marker amrtwin keeps beside the file: never a file of the user's under its name.
  const fs::path marker_path = fileMarkerPath(dest);
  const std::optional<ResultMarker> marker = readMarkerFile(marker_path);
  if (fs::exists(fs::symlink_status(marker_path, ec)) && !marker)
    refuse(t, "a path whose marker name amrtwin may write",
           "'" + marker_path.string() + "', a file amrtwin did not write, beside it");
  const fs::file_status st = fs::symlink_status(dest, ec);
  if (!fs::exists(st)) return;
  if (!fs::is_regular_file(st))
    refuse(t, "a file path", fs::is_directory(st) ? "a folder" : "a special file");
  if (rules.overwrite) return;
  const std::string name = dest.filename().string();
  if (marker && marker->hashes.count(name)) {
    if (marker->hashes.at(name) == contentHash(dest)) return;
    refuse(t, "a new file or one amrtwin wrote, as it wrote it (give --overwrite to replace it)",
           "a file amrtwin wrote, edited since (its content differs from the hash in '" +
               marker_path.string() + "')");
  }
  std::ifstream in(dest, std::ios::binary);
  std::string first;
  std::getline(in, first);
  if (first == rules.own_first_line)
    refuse(t, "a new file or one amrtwin wrote, as it wrote it (give --overwrite to replace it)",
           "a file that begins as amrtwin's but has no record of its content beside it (no '" +
               marker_path.string() + "': an older amrtwin's, or it was removed)");
  refuse(t, "a new file or one amrtwin wrote (give --overwrite to replace another)",
         "a file amrtwin did not write");
}

std::string commandLine(int argc, const char* const* argv) {
  std::string s;
  for (int i = 0; i < argc; ++i) {
    std::string a = argv[i];
    if (a.empty() || a.find_first_of(" \t\n'\"\\$") != std::string::npos) {
      std::string q = "'";
      for (char c : a) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
      a = q + "'";
    }
    s += (i ? " " : "") + a;
  }
  return s;
}

}  // namespace amr
