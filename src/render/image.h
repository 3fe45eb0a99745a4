// An 8-bit RGB image, rows top to bottom, and its PNG encoding (libpng).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace amr {

struct Image {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgb;  // width·height·3
  const std::uint8_t* at(int x, int y) const {
    return &rgb[(static_cast<size_t>(y) * width + x) * 3];
  }
};

// Writes `img` as PNG; throws std::runtime_error naming the file on failure. zlib level 1 and no
// row filter: snapshots are flat colours, and encoding time matters more than a few kilobytes.
void writePng(const Image& img, const std::string& path);

}  // namespace amr
