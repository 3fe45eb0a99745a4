// Text and boxes drawn straight into an Image's pixels: a 5×7 bitmap font, for the videos'
// overlays (time, speed, current, state of charge), which OpenGL 1 cannot write.
#pragma once

#include <Eigen/Core>
#include <string>

#include "render/image.h"

namespace amr {

constexpr int kGlyphWidth = 5, kGlyphHeight = 7;
constexpr int kGlyphAdvance = kGlyphWidth + 1;  // a column free between letters

// The width [px] `text` takes at `scale` pixels a font dot.
int textWidth(const std::string& text, int scale);

// Draws `text` with its top-left corner at (x, y), each font dot `scale`×`scale` pixels, clipped
// to the image. The font holds digits, a-z, the capitals A C I S V W and " .,:;-+=/%()x";
// another character throws std::invalid_argument (a caller's mistake, not input).
void drawText(Image& img, int x, int y, const std::string& text, int scale,
              const Eigen::Vector3i& rgb);

// Fills the rectangle [x, x + w) × [y, y + h), clipped, blending `rgb` over the image by
// `opacity` (0..1): a panel under text that keeps the picture faintly visible.
void fillRect(Image& img, int x, int y, int w, int h, const Eigen::Vector3i& rgb, double opacity);

}  // namespace amr
