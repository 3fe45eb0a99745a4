// A scale bar drawn into a picture from above: a bar of a round length (1, 2 or 5 × 10^k m) with
// its label, in the bottom-left corner on a light panel, so that a snapshot shared alone still says
// how large the floor is.
#pragma once

#include <string>

#include "render/camera.h"
#include "render/image.h"

namespace amr {

// The bar's longest round length that spans at most this share of the picture's width.
constexpr double kScaleBarMaxWidthShare = 0.25;

// The round length [m] for a view `visible_width_m` wide: 1, 2 or 5 × 10^k, at most
// kScaleBarMaxWidthShare of it.
double scaleBarLength_m(double visible_width_m);

// Where the bar lies: pixel columns [x0, x1) on the rows [y, y + thickness), and its label.
struct ScaleBar {
  double length_m = 0;
  int x0_px = 0, x1_px = 0, y_px = 0, thickness_px = 0;
  std::string label;  // "0.5 m"
};

// The bar for a top-down camera (Camera::Kind::TopDown; another camera has no one scale: throws
// std::invalid_argument).
ScaleBar scaleBarFor(const Camera& cam);

// Draws scaleBarFor(cam) into `img`, which the camera rendered: the bar and its end ticks black,
// the label above it, a white panel at 75 % under both.
void drawScaleBar(Image& img, const Camera& cam);

}  // namespace amr
