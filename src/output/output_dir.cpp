#include "output/output_dir.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <stdexcept>

#include "common/interrupt.h"
#include "output/result_marker.h"
#include "output/staging_names.h"

namespace amr {

namespace fs = std::filesystem;

namespace {

void warn(const std::string& what) { std::fprintf(stderr, "amrtwin: warning: %s\n", what.c_str()); }

// What a killed run left beside `dest`, when it carries amrtwin's marker: a staging folder is
// removed; an earlier result it had set aside is put back when `dest` is missing (the run died
// between its two renames), and removed otherwise.
void recoverStale(const fs::path& dest) {
  std::error_code ec;
  for (const char* tag : {"old", "staging"})
    for (const fs::path& p : staleSiblings(dest, tag)) {
      if (!fs::is_directory(fs::symlink_status(p, ec)) || !readMarker(p)) continue;
      if (std::string(tag) == "old" && !fs::exists(fs::symlink_status(dest, ec))) {
        fs::rename(p, dest, ec);
        if (!ec)
          warn("put back the earlier result '" + dest.string() +
               "' that a killed run had set aside");
        continue;
      }
      fs::remove_all(p, ec);
      if (ec)
        warn("could not remove '" + p.string() + "', left by a killed run (" + ec.message() + ")");
    }
}

// The new result keeps the permissions of the folder it replaces (setgid and sticky bits too).
void keepPermissions(const fs::path& from, const fs::path& to) {
  std::error_code ec;
  fs::permissions(to, fs::status(from, ec).permissions(), ec);
}

}  // namespace

OutputDir::OutputDir(OutputTarget target) : target_(std::move(target)) {
  checkFolderTarget(target_);
  destination_ = fs::absolute(target_.path).lexically_normal();
  if (destination_.filename().empty()) destination_ = destination_.parent_path();
  created_ = createFolders(destination_.parent_path());
  recoverStale(destination_);
  staging_ = siblingPath(destination_, "staging");
  std::error_code ec;
  if (fs::exists(fs::symlink_status(staging_, ec)) || !fs::create_directory(staging_, ec) || ec) {
    removeEmptyFolders(created_);
    throw std::runtime_error("cannot create the staging folder '" + staging_.string() +
                             "': " + (ec ? ec.message() : "it exists"));
  }
  ResultMarker m;
  m.kind = ResultMarker::Kind::Staging;
  m.command = target_.command;
  try {
    writeTextFile((staging_ / kMarkerFile).string(), markerText(m));
  } catch (...) {
    fs::remove_all(staging_, ec);
    removeEmptyFolders(created_);
    throw;
  }
}

OutputDir::~OutputDir() {
  if (committed_) return;
  std::error_code ec;
  fs::remove_all(staging_, ec);
  removeEmptyFolders(created_);
}

std::string OutputDir::path(const std::string& file) const {
  const fs::path p = staging_ / file;
  fs::create_directories(p.parent_path());
  return p.string();
}

void OutputDir::commit() {
  throwIfInterrupted();
  ResultMarker m;
  m.command = target_.command;
  m.entries = listEntries(staging_);
  m.hashes = contentHashes(staging_, m.entries);
  writeTextFile((staging_ / kMarkerFile).string(), markerText(m));
  checkFolderTarget(target_);  // the destination may have changed while the command ran
  std::error_code ec;
  const bool earlier = fs::exists(fs::symlink_status(destination_, ec));
  const fs::path aside = siblingPath(destination_, "old");
  if (earlier) {
    keepPermissions(destination_, staging_);
    fs::rename(destination_, aside, ec);
    if (ec)
      throw std::runtime_error("cannot set the earlier result '" + destination_.string() +
                               "' aside (" + ec.message() + "); it is unchanged");
  }
  fs::rename(staging_, destination_, ec);
  if (ec) {
    std::error_code back;
    if (earlier) fs::rename(aside, destination_, back);
    throw std::runtime_error(
        "cannot move the results into '" + destination_.string() + "' (" + ec.message() + ")" +
        (!earlier ? ""
         : back   ? "; the earlier result is at '" + aside.string() + "', the next run puts it back"
                  : "; the earlier result is unchanged"));
  }
  committed_ = true;
  if (!earlier) return;
  // Something may have been added to the earlier result since the check: then it is kept.
  const auto old = readMarker(aside);
  std::vector<std::string> foreign;
  try {
    if (old) foreign = foreignEntries(aside, *old);
  } catch (const fs::filesystem_error& e) {
    foreign.push_back(e.what());
  }
  if (!old || !foreign.empty()) {
    warn("kept the earlier result at '" + aside.string() + "': it now holds '" +
         (foreign.empty() ? std::string("no marker") : foreign.front()) +
         "', which amrtwin did not write");
    return;
  }
  fs::remove_all(aside, ec);
  if (ec)
    warn("could not remove the earlier result set aside at '" + aside.string() + "' (" +
         ec.message() + ")");
}

void writeTextFile(const std::string& path, const std::string& text) {
  writeStreamedFile(path, [&](std::ostream& out) { out << text; });
}

void writeStreamedFile(const std::string& path, const std::function<void(std::ostream&)>& fill) {
  errno = 0;
  std::ofstream out(path, std::ios::binary);
  if (out) fill(out);
  out.close();  // a full disk shows up here, when the buffer is flushed
  if (!out) throw std::runtime_error(cannotWrite(path));
}

std::string cannotWrite(const std::string& path) {
  return "cannot write '" + path + "'" +
         (errno ? std::string(" (") + std::strerror(errno) + ")" : "");
}

}  // namespace amr
