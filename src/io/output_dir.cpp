#include "io/output_dir.h"

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <stdexcept>

namespace amr {

namespace fs = std::filesystem;

OutputDir::OutputDir(std::string destination) : destination_(std::move(destination)) {
  fs::path dest = fs::path(destination_).lexically_normal();
  if (dest.filename().empty()) dest = dest.parent_path();
  staging_ = (dest.parent_path() / ("." + dest.filename().string() + ".partial-" +
                                    std::to_string(::getpid()))).string();
  std::error_code ec;
  if (!dest.parent_path().empty()) fs::create_directories(dest.parent_path(), ec);
  fs::remove_all(staging_, ec);
  if (!fs::create_directories(staging_, ec) || ec)
    throw std::runtime_error("cannot create output folder next to '" + destination_ + "': " + ec.message());
}

OutputDir::~OutputDir() {
  if (!committed_) {
    std::error_code ec;
    fs::remove_all(staging_, ec);
  }
}

std::string OutputDir::path(const std::string& file) const {
  const fs::path p = fs::path(staging_) / file;
  fs::create_directories(p.parent_path());
  return p.string();
}

void OutputDir::commit() {
  std::error_code ec;
  fs::remove_all(destination_, ec);
  fs::rename(staging_, destination_, ec);
  if (ec) throw std::runtime_error("cannot move results into '" + destination_ + "': " + ec.message());
  committed_ = true;
}

void writeTextFile(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
  if (!out) throw std::runtime_error("cannot write '" + path + "'");
}

}  // namespace amr
