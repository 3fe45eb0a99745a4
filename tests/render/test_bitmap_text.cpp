// The overlay font: text lands where asked at its scale, clipped at the image's edges, and a
// character the font lacks is refused rather than drawn as something else.
#include <catch2/catch.hpp>
#include <stdexcept>

#include "render/bitmap_text.h"

using namespace amr;

namespace {
Image blank(int w, int h) {
  Image img;
  img.width = w;
  img.height = h;
  img.rgb.assign(static_cast<size_t>(w) * h * 3, 0);
  return img;
}
// The bounding box of the lit pixels.
struct Box {
  int x0 = 1 << 30, y0 = 1 << 30, x1 = -1, y1 = -1;
};
Box litBox(const Image& img) {
  Box b;
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x)
      if (img.at(x, y)[0]) {
        b.x0 = std::min(b.x0, x);
        b.y0 = std::min(b.y0, y);
        b.x1 = std::max(b.x1, x);
        b.y1 = std::max(b.y1, y);
      }
  return b;
}
}  // namespace

TEST_CASE("text fills the box its width and the glyph height give, at its scale") {
  Image img = blank(100, 40);
  drawText(img, 10, 5, "SoC 8", 2, {255, 255, 255});
  const Box b = litBox(img);
  CHECK(b.x0 == 10);  // 'S' has a dot in its left column, '8' in its right
  CHECK(b.x1 == 10 + textWidth("SoC 8", 2) - 1);
  CHECK(b.y0 == 5);
  CHECK(b.y1 == 5 + 2 * kGlyphHeight - 1);
  CHECK(textWidth("SoC 8", 2) == 2 * (5 * kGlyphAdvance - 1));
}

TEST_CASE("different characters draw different dots, the same draw the same") {
  Image a = blank(8, 8), b = blank(8, 8), c = blank(8, 8);
  drawText(a, 0, 0, "0", 1, {255, 0, 0});
  drawText(b, 0, 0, "8", 1, {255, 0, 0});
  drawText(c, 0, 0, "0", 1, {255, 0, 0});
  CHECK(a.rgb != b.rgb);
  CHECK(a.rgb == c.rgb);
}

TEST_CASE("text past the edges is clipped, and a character the font lacks is refused") {
  Image img = blank(10, 10);
  drawText(img, -3, 6, "A%", 3, {255, 255, 255});  // mostly outside: no write out of bounds
  CHECK(litBox(img).x1 == 9);
  CHECK_THROWS_AS(drawText(img, 0, 0, "#", 1, {255, 255, 255}), std::invalid_argument);
}

TEST_CASE("a panel blends its colour over the picture by its opacity") {
  Image img = blank(4, 4);
  for (auto& v : img.rgb) v = 200;
  fillRect(img, 1, 1, 10, 10, {0, 0, 100}, 0.5);
  CHECK(int(img.at(0, 0)[0]) == 200);  // outside
  CHECK(int(img.at(3, 3)[0]) == 100);  // (200 + 0) / 2
  CHECK(int(img.at(3, 3)[2]) == 150);  // (200 + 100) / 2
}
