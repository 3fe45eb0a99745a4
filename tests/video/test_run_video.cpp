// The run's video as a player reads it: it decodes, it has a frame for every 1/25 s of the run,
// it changes, and the solid robot's pixels in the overview follow the logged path.
#include <catch2/catch.hpp>
#include <cmath>

#include "../io/temp_dir.h"
#include "decoded_video.h"
#include "report/run_video.h"
#include "run/run_scenario.h"
#include "scenario/scenario.h"
#include "video/video_encoder.h"

using namespace amr;

namespace {

// A 0.4 m leg, a pivot, a 0.3 m leg: x then y move, about 4 s (100 frames) of the default robot.
const char* kShortRun = R"(name: video_test
robot:
  urdf: )" AMRTWIN_SOURCE_DIR R"(/urdf/amr_skid4.urdf
  motor: )" AMRTWIN_SOURCE_DIR R"(/urdf/motors/pololu_37d_12v_50to1.yaml
route:
  strategy: sharp
  waypoints_m: [[0, 0], [0.4, 0], [0.4, 0.3]]
limits: {v_max_m_s: 0.3, a_max_m_s2: 0.5, w_max_rad_s: 2.7, alpha_max_rad_s2: 6.0}
driver: {supply_V: 12}
sim: {dt_s: 0.001, log_interval_s: 0.01}
)";

// The chassis is blue-grey: its blue channel 15 above its red, which the grey floor, the grey
// path, the orange waypoints and the green ghost over the floor are not (test_renderer.cpp).
constexpr int kBlueOverRed = 15;
// The chassis is centred on the base frame (urdf/amr_skid4.urdf) and symmetric, so its pixels'
// centroid is the projected position; 3 px (1 cm at this overview's 3.5 mm a pixel) allows the
// wheels' partial cover of its edges and H.264's blur of them.
constexpr double kCentroidTolerance_px = 3.0;
// Frames are the same picture only if nearly every pixel agrees; a moving robot changes
// thousands. 2 of 255 a channel on average: far above H.264's noise on a still frame.
constexpr double kDifferentFrames = 2.0;
// The overview's label panel, left out of the robot search.
constexpr int kLabelRows = 12;
// A flat patch's colour through the encoder's RGB to 4:2:0 conversion, H.264 and the decoder's
// conversion back: each 8-bit conversion rounds by a level or two, H.264 at CRF 28 keeps a flat
// block within a few more. A wrong coefficient or a swapped Cb/Cr is off by tens.
constexpr int kColourRoundTrip = 8;

struct Centroid {
  double x = 0, y = 0;
  int n = 0;
};
Centroid chassisCentroid(const Image& frame) {
  Centroid c;
  for (int y = kLabelRows; y < kVideoViewHeight_px; ++y)
    for (int x = 0; x < kVideoViewWidth_px; ++x) {
      const std::uint8_t* p = frame.at(x, y);
      if (int(p[2]) > int(p[0]) + kBlueOverRed) {
        c.x += x;
        c.y += y;
        ++c.n;
      }
    }
  if (c.n) {
    c.x /= c.n;
    c.y /= c.n;
  }
  return c;
}

double meanDifference(const Image& a, const Image& b) {
  double d = 0;
  for (size_t i = 0; i < a.rgb.size(); ++i) d += std::abs(int(a.rgb[i]) - int(b.rgb[i]));
  return d / static_cast<double>(a.rgb.size());
}

}  // namespace

TEST_CASE("a frame's colours come back from the file", "[video]") {
  test::TempDir dir("video_colours");
  // Four 32×24 patches: red, green, blue and the floor's darker grey.
  const int w = 64, h = 48;
  const std::uint8_t patch[4][3] = {{230, 40, 30}, {30, 200, 60}, {40, 50, 220}, {238, 238, 243}};
  Image img;
  img.width = w;
  img.height = h;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      img.rgb.insert(img.rgb.end(), patch[(y >= h / 2) * 2 + (x >= w / 2)],
                     patch[(y >= h / 2) * 2 + (x >= w / 2)] + 3);
  const std::string file = dir.path(std::string("flat.") + videoFormat().extension);
  VideoEncoder video(file, w, h, kVideoFps);
  for (int k = 0; k < 3; ++k) video.add(img);
  video.finish();
  const test::DecodedVideo v = test::decodeVideo(file);
  REQUIRE(v.frames.size() == 3);
  for (int q = 0; q < 4; ++q) {
    const std::uint8_t* got = v.frames.back().at((q % 2) * w / 2 + w / 4, (q / 2) * h / 2 + h / 4);
    for (int c = 0; c < 3; ++c) CHECK(std::abs(int(got[c]) - int(patch[q][c])) <= kColourRoundTrip);
  }
}

TEST_CASE("a run's video decodes, lasts the run and shows the robot where the log has it",
          "[video]") {
  test::TempDir dir("video");
  const Scenario sc = loadScenario(dir.write("short.yaml", kShortRun));
  RunOptions opt;
  opt.analytic_variants = {Variant::Extended};  // a ghost beside the solid physics robot
  opt.physics_tracked = false;
  const ScenarioRun run = runScenario(sc, opt);
  const PictureOptions pic;
  const VideoFigure fig = writeRunVideo(run, pic, dir.path("video"), "video/");
  CHECK(fig.file == std::string("video/run.") + videoFormat().extension);
  CHECK(fig.poster == "video/poster.png");

  const test::DecodedVideo v = test::decodeVideo(dir.path(fig.file));
  const VideoPlan plan = videoPlan(run, pic);
  const BackendResult& physics = run.results.back();
  REQUIRE(physics.backend == "physics");
  // A frame every 1/25 s from the start to the end of the run, real time.
  CHECK(plan.frames == static_cast<int>(std::floor(physics.duration_s * kVideoFps)) + 1);
  REQUIRE(static_cast<int>(v.frames.size()) == plan.frames);
  CHECK(v.fps == Approx(kVideoFps));
  CHECK(v.duration_s == Approx(plan.frames / double(kVideoFps)).margin(1.0 / kVideoFps));
  CHECK(v.frames.front().width == kVideoWidth_px);
  CHECK(v.frames.front().height == kVideoHeight_px);
  CHECK(meanDifference(v.frames.front(), v.frames.back()) > kDifferentFrames);

  // The solid (physics) robot's chassis in the overview, every tenth frame, against its log.
  const auto at = [&](double t) {
    const LogRow* row = &physics.log.front();
    for (const auto& r : physics.log)
      if (r.t_s <= t + 1e-9) row = &r;
    return row->pose;
  };
  double travelled_px = 0;
  Centroid first;
  for (int k = 0; k < plan.frames; k += 10) {
    const Centroid c = chassisCentroid(v.frames[k]);
    REQUIRE(c.n > 0);
    const Pose2 p = at(plan.frameTime(k));
    double x, y;
    REQUIRE(plan.overview.project({p.x_m, p.y_m, 0.0}, x, y));
    CHECK(std::hypot(c.x - x, c.y - y) < kCentroidTolerance_px);
    if (k == 0) first = c;
    travelled_px = std::max(travelled_px, std::hypot(c.x - first.x, c.y - first.y));
  }
  // It went 0.4 m along x and 0.3 m along y: far more pixels than the tolerance.
  CHECK(travelled_px > 20 * kCentroidTolerance_px);
}
