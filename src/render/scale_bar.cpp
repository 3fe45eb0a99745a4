#include "render/scale_bar.h"

#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "render/bitmap_text.h"

namespace amr {
namespace {
// [px] The bar's distance from the picture's left and bottom edges, its thickness, the ticks'
// height above it, the panel's border, the label's font scale and its gap above the ticks.
constexpr int kMargin = 12, kThickness = 3, kTick = 6, kPad = 5, kFontScale = 2, kGap = 3;
}  // namespace

double scaleBarLength_m(double visible_width_m) {
  const double most = kScaleBarMaxWidthShare * visible_width_m;
  double decade = std::pow(10.0, std::floor(std::log10(most)));
  for (const double m : {5.0, 2.0, 1.0})
    if (m * decade <= most) return m * decade;
  return decade;  // rounding at an exact power of ten
}

ScaleBar scaleBarFor(const Camera& cam) {
  if (cam.kind != Camera::Kind::TopDown)
    throw std::invalid_argument("a scale bar needs a camera from above");
  const double px_per_m = cam.height_px / (2.0 * cam.top_down_half_height_m);
  ScaleBar b;
  b.length_m = scaleBarLength_m(cam.width_px / px_per_m);
  b.x0_px = kMargin;
  b.x1_px = kMargin + static_cast<int>(std::lround(b.length_m * px_per_m));
  b.thickness_px = kThickness;
  b.y_px = cam.height_px - kMargin - kThickness;
  char text[32];
  std::snprintf(text, sizeof text, "%g m", b.length_m);
  b.label = text;
  return b;
}

void drawScaleBar(Image& img, const Camera& cam) {
  const ScaleBar b = scaleBarFor(cam);
  const Eigen::Vector3i black(0, 0, 0), white(255, 255, 255);
  const int text_h = kGlyphHeight * kFontScale;
  const int top = b.y_px - kTick - kGap - text_h;
  const int width = std::max(b.x1_px - b.x0_px, textWidth(b.label, kFontScale));
  fillRect(img, b.x0_px - kPad, top - kPad, width + 2 * kPad,
           b.y_px + b.thickness_px - top + 2 * kPad, white, 0.75);
  fillRect(img, b.x0_px, b.y_px, b.x1_px - b.x0_px, b.thickness_px, black, 1.0);
  for (const int x : {b.x0_px, b.x1_px - b.thickness_px})  // the ends, a tick up from each
    fillRect(img, x, b.y_px - kTick, b.thickness_px, kTick, black, 1.0);
  drawText(img, b.x0_px, top, b.label, kFontScale, black);
}

}  // namespace amr
