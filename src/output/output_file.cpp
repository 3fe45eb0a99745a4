#include "output/output_file.h"

#include <cerrno>
#include <stdexcept>

#include "common/interrupt.h"
#include "output/output_dir.h"
#include "output/result_marker.h"
#include "output/staging_names.h"

namespace amr {

namespace fs = std::filesystem;

namespace {
// A partial file is amrtwin's when it is empty or starts as amrtwin's files there do.
bool isOwnPartial(const fs::path& p, const std::string& first_line) {
  std::error_code ec;
  if (!fs::is_regular_file(fs::symlink_status(p, ec))) return false;
  std::ifstream in(p, std::ios::binary);
  std::string first;
  return !std::getline(in, first) || first.empty() || first == first_line ||
         first_line.rfind(first, 0) == 0;
}
}  // namespace

OutputFile::OutputFile(OutputTarget target, FileTargetRules rules)
    : target_(std::move(target)), rules_(std::move(rules)) {
  checkFileTarget(target_, rules_);
  destination_ = fs::absolute(target_.path).lexically_normal();
  partial_ = siblingPath(destination_, "partial");
}

OutputFile::~OutputFile() {
  if (committed_) return;
  out_.close();
  std::error_code ec;
  fs::remove(partial_, ec);
  removeEmptyFolders(created_);
}

void OutputFile::write(const std::string& text) {
  if (!out_.is_open()) {
    created_ = createFolders(destination_.parent_path());
    std::error_code ec;
    for (const fs::path& p : staleSiblings(destination_, "partial"))
      if (isOwnPartial(p, rules_.own_first_line)) fs::remove(p, ec);
    errno = 0;
    out_.open(partial_, std::ios::binary);
  }
  out_ << text;
  if (!out_) throw std::runtime_error(cannotWrite(partial_.string()));
}

void OutputFile::commit() {
  throwIfInterrupted();
  if (!out_.is_open()) write("");
  out_.close();  // a full disk shows up here, when the buffer is flushed
  if (!out_) throw std::runtime_error(cannotWrite(partial_.string()));
  checkFileTarget(target_, rules_);  // the destination may have changed while the command ran
  std::error_code ec;
  fs::rename(partial_, destination_, ec);
  if (ec)
    throw std::runtime_error("cannot write '" + destination_.string() + "' (" + ec.message() + ")");
  committed_ = true;
  // What amrtwin wrote, so that the next writer replaces it only as it was written.
  const std::string name = destination_.filename().string();
  ResultMarker m;
  m.command = target_.command;
  m.entries = {name};
  m.hashes = contentHashes(destination_.parent_path(), m.entries);
  writeTextFile(fileMarkerPath(destination_).string(), markerText(m));
}

}  // namespace amr
