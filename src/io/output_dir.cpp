#include "io/output_dir.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <stdexcept>

#include "common/interrupt.h"
#include "io/result_marker.h"
#include "io/staging_names.h"

namespace amr {

namespace fs = std::filesystem;

namespace {
// Removes a killed run's staging and set-aside folders, when they carry amrtwin's marker.
void removeStale(const fs::path& dest) {
  for (const char* tag : {"staging", "old"})
    for (const fs::path& p : staleSiblings(dest, tag)) {
      std::error_code ec;
      if (fs::is_directory(fs::symlink_status(p, ec)) && readMarker(p)) fs::remove_all(p, ec);
    }
}
}  // namespace

OutputDir::OutputDir(OutputTarget target) : target_(std::move(target)) {
  checkFolderTarget(target_);
  destination_ = fs::absolute(target_.path).lexically_normal();
  if (destination_.filename().empty()) destination_ = destination_.parent_path();
  std::error_code ec;
  fs::create_directories(destination_.parent_path(), ec);
  if (ec) throw std::runtime_error("cannot create '" + destination_.parent_path().string() + "': " + ec.message());
  removeStale(destination_);
  staging_ = siblingPath(destination_, "staging");
  if (fs::exists(fs::symlink_status(staging_, ec)) || !fs::create_directory(staging_, ec) || ec)
    throw std::runtime_error("cannot create the staging folder '" + staging_.string() + "': " +
                             (ec ? ec.message() : "it exists"));
  ResultMarker m;
  m.kind = ResultMarker::Kind::Staging;
  m.command = target_.command;
  try {
    writeTextFile((staging_ / kMarkerFile).string(), markerText(m));
  } catch (...) {
    fs::remove_all(staging_, ec);
    throw;
  }
}

OutputDir::~OutputDir() {
  if (committed_) return;
  std::error_code ec;
  fs::remove_all(staging_, ec);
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
  writeTextFile((staging_ / kMarkerFile).string(), markerText(m));
  checkFolderTarget(target_);  // the destination may have changed while the command ran
  std::error_code ec;
  const bool earlier = fs::exists(fs::symlink_status(destination_, ec));
  const fs::path aside = siblingPath(destination_, "old");
  if (earlier) {
    fs::rename(destination_, aside, ec);
    if (ec) throw std::runtime_error("cannot set the earlier result '" + destination_.string() + "' aside (" +
                                     ec.message() + "); it is unchanged");
  }
  fs::rename(staging_, destination_, ec);
  if (ec) {
    std::error_code back;
    if (earlier) fs::rename(aside, destination_, back);
    throw std::runtime_error("cannot move the results into '" + destination_.string() + "' (" + ec.message() + ")" +
                             (!earlier ? "" : back ? "; the earlier result is at '" + aside.string() + "'"
                                                   : "; the earlier result is unchanged"));
  }
  committed_ = true;
  if (earlier) {
    fs::remove_all(aside, ec);
    if (ec)
      std::fprintf(stderr, "amrtwin: warning: could not remove the earlier result set aside at '%s' (%s)\n",
                   aside.c_str(), ec.message().c_str());
  }
}

void writeTextFile(const std::string& path, const std::string& text) {
  errno = 0;
  std::ofstream out(path, std::ios::binary);
  out << text;
  out.close();  // a full disk shows up here, when the buffer is flushed
  if (!out) throw std::runtime_error("cannot write '" + path + "'" + (errno ? std::string(" (") + std::strerror(errno) + ")" : ""));
}

}  // namespace amr
