// The offscreen renderer draws the robot where its pose says, at the size asked, and fails with a
// clear error instead of crashing.
#include <catch2/catch.hpp>
#include <cmath>
#include <fstream>

#include "../io/temp_dir.h"
#include "render/offscreen_renderer.h"
#include "scenario/scenario.h"

using namespace amr;

namespace {
struct Fixture {
  Scenario sc = loadScenario(AMRTWIN_SOURCE_DIR "/worlds/square_sharp_corners.yaml");
  Scene scene;
  Fixture() {
    scene.robot = &sc.run.robot;
    scene.waypoints_m = sc.route.waypoints_m;
  }
};
// A pixel's distance from another in RGB units.
int diff(const Image& a, const Image& b, int x, int y) {
  int d = 0;
  for (int c = 0; c < 3; ++c) d += std::abs(int(a.at(x, y)[c]) - int(b.at(x, y)[c]));
  return d;
}
// Supersampled edges blend a pixel or two; a pixel this far from any edge is one colour.
constexpr int kSameColour = 6;
// The robot against the floor it hides: a summed RGB difference above 60 of 765 is a different
// surface, ten times what blending or lighting noise gives (kSameColour).
constexpr int kOtherSurface = 60;
// The chassis is blue-grey: its blue channel 15 above its red, which the grey floor is not.
constexpr int kBlueOverRed = 15;
}  // namespace

TEST_CASE("the robot appears at the pixel its pose projects to, and only there") {
  Fixture f;
  OffscreenRenderer r;
  const Camera cam = topDownFraming({0, 0}, {1, 1}, 320, 240, 0.3);
  const Image empty = r.render(f.scene, cam);
  f.scene.robots = {{0.3, 0.6, 0.4, {}}};
  const Image with = r.render(f.scene, cam);
  // The chassis top centre: 0.03 m above the axle, half of its 0.10 m height above that.
  double x, y;
  REQUIRE(cam.project({0.3, 0.6, 0.06 + 0.03 + 0.05}, x, y));
  const int px = static_cast<int>(x), py = static_cast<int>(y);
  CHECK(diff(empty, with, px, py) > kOtherSurface);
  const uint8_t* c = with.at(px, py);  // the chassis' blue-grey, lit from above
  CHECK(int(c[2]) > int(c[0]) + kBlueOverRed);
  // Far from the robot the two images agree.
  double fx, fy;
  REQUIRE(cam.project({1.0, 0.1, 0.0}, fx, fy));
  CHECK(diff(empty, with, static_cast<int>(fx), static_cast<int>(fy)) <= kSameColour);
}

TEST_CASE("a snapshot at another pose differs where the robot moved, and nowhere else") {
  Fixture f;
  OffscreenRenderer r;
  const Camera cam = obliqueView({0.5, 0.5, 0.0}, 2.5, 400, 300);
  f.scene.robots = {{0.2, 0.2, 0.0, {}}};
  const Image a = r.render(f.scene, cam);
  f.scene.robots = {{0.8, 0.7, 1.0, {}}};
  const Image b = r.render(f.scene, cam);
  for (const auto& p : {Eigen::Vector3d(0.2, 0.2, 0.12), Eigen::Vector3d(0.8, 0.7, 0.12)}) {
    double x, y;
    REQUIRE(cam.project(p, x, y));
    CHECK(diff(a, b, static_cast<int>(x), static_cast<int>(y)) > kOtherSurface);
  }
  CHECK(diff(a, b, 5, 5) <= kSameColour);  // the far floor
}

TEST_CASE("images and PNG files have the size asked") {
  Fixture f;
  OffscreenRenderer r;
  test::TempDir dir("png");
  Camera cam = obliqueView({0, 0, 0}, 2.0, 333, 211);
  const Image img = r.render(f.scene, cam);
  CHECK(img.width == 333);
  CHECK(img.height == 211);
  const std::string path = dir.path("x.png");
  writePng(img, path);
  std::ifstream in(path, std::ios::binary);
  unsigned char h[24];
  in.read(reinterpret_cast<char*>(h), 24);
  CHECK(h[1] == 'P');
  CHECK(((h[16] << 24) | (h[17] << 16) | (h[18] << 8) | h[19]) == 333);  // IHDR width
  CHECK(((h[20] << 24) | (h[21] << 16) | (h[22] << 8) | h[23]) == 211);  // IHDR height
}

TEST_CASE("a size the GL context cannot draw is a clear error, not a crash") {
  Fixture f;
  OffscreenRenderer r;
  Camera cam = obliqueView({0, 0, 0}, 2.0, 100000, 10);
  try {
    r.render(f.scene, cam);
    FAIL("rendered 100000 px wide");
  } catch (const RenderError& e) {
    CHECK(std::string(e.what()).find("OSMesa cannot draw 100000x10") != std::string::npos);
  }
  cam.width_px = 0;
  CHECK_THROWS_AS(r.render(f.scene, cam), RenderError);
  CHECK_THROWS_AS(writePng(Image{}, "/nonexistent/dir/x.png"), std::runtime_error);
  // The renderer still works afterwards.
  cam.width_px = 64;
  cam.height_px = 48;
  CHECK(r.render(f.scene, cam).width == 64);
}
