// The overview's scale bar: a round length chosen by the view's width, drawn into the rendered
// picture as long in pixels as the camera projects that length on the floor.
#include <catch2/catch.hpp>
#include <cmath>

#include "render/offscreen_renderer.h"
#include "render/scale_bar.h"
#include "scenario/scenario.h"

using namespace amr;

namespace {
// [px] The bar's ends are rounded to whole pixels: its drawn length is the projected one within
// one pixel.
constexpr double kPixelRounding = 1.0;

bool black(const Image& img, int x, int y) {
  const uint8_t* p = img.at(x, y);
  return p[0] == 0 && p[1] == 0 && p[2] == 0;
}
}  // namespace

TEST_CASE("scale bar: 1, 2 or 5 × 10^k m, at most a quarter of the view's width") {
  CHECK(scaleBarLength_m(2.0) == Approx(0.5));
  CHECK(scaleBarLength_m(4.0) == Approx(1.0));
  CHECK(scaleBarLength_m(9.0) == Approx(2.0));
  CHECK(scaleBarLength_m(0.3) == Approx(0.05));
  CHECK(scaleBarLength_m(400.0) == Approx(100.0));
  for (double width : {0.37, 1.9, 3.3, 17.0, 123.0}) {
    const double l = scaleBarLength_m(width);
    CHECK(l <= kScaleBarMaxWidthShare * width);
    CHECK(l > 0.4 * kScaleBarMaxWidthShare * width);  // the next round length would not fit
  }
}

TEST_CASE("scale bar: drawn into a picture from above as long as the camera projects its length") {
  const Scenario sc = loadScenario(AMRTWIN_SOURCE_DIR "/worlds/square_sharp_corners.yaml");
  Scene scene;
  scene.robot = &sc.run.robot;
  scene.waypoints_m = sc.route.waypoints_m;
  OffscreenRenderer r;
  for (const double margin : {0.35, 2.0}) {  // two views: two round lengths
    const Camera cam = topDownFraming({0, 0}, {1, 1}, 400, 300, margin);
    Image img = r.render(scene, cam);
    drawScaleBar(img, cam);
    const ScaleBar bar = scaleBarFor(cam);
    INFO("margin " << margin << " m: bar " << bar.label);
    // The longest run of black pixels on the bar's middle row.
    const int row = bar.y_px + bar.thickness_px / 2;
    int best = 0, run = 0, first = -1, start = 0;
    for (int x = 0; x < img.width; ++x) {
      run = black(img, x, row) ? run + 1 : 0;
      if (run == 1) start = x;
      if (run > best) {
        best = run;
        first = start;
      }
    }
    // The camera's projection of the bar's length on the floor.
    double x0, y0, x1, y1;
    REQUIRE(cam.project({0.0, 0.5, 0.0}, x0, y0));
    REQUIRE(cam.project({bar.length_m, 0.5, 0.0}, x1, y1));
    CHECK(best == Approx(std::abs(x1 - x0)).margin(kPixelRounding));
    CHECK(first == bar.x0_px);
    // Its label says the length, with its unit.
    CHECK(bar.label == (margin < 1 ? "0.5 m" : "1 m"));  // views 2.27 and 6.67 m wide
  }
}
