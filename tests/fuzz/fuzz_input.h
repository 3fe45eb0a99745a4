// Shared by the fuzz targets: each input is written to a file in a private scratch tree (the
// readers take paths, as users give them), beside copies of the embedded robot and motor files so
// that a scenario's relative paths resolve. Only InputError is a clean refusal: any other
// exception escapes and libFuzzer reports it, as it does crashes and sanitizer findings.
#pragma once

#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "io/embedded.h"

namespace amr::fuzz {

inline const std::filesystem::path& scratch() {
  static const std::filesystem::path root = [] {
    char tmpl[] = "/tmp/amrtwin-fuzz-XXXXXX";
    const char* made = ::mkdtemp(tmpl);
    if (!made) std::abort();
    const std::filesystem::path r = made;
    for (const auto& f : embedded::files()) {
      std::filesystem::create_directories((r / f.path).parent_path());
      std::ofstream(r / f.path, std::ios::binary) << f.text;
    }
    return r;
  }();
  return root;
}

// Writes the input as `relative` in the scratch tree and returns its path.
inline std::string inputFile(const uint8_t* data, size_t size, const std::string& relative) {
  const std::filesystem::path p = scratch() / relative;
  std::ofstream(p, std::ios::binary | std::ios::trunc)
      .write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  return p.string();
}

}  // namespace amr::fuzz
