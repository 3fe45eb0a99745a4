// Benchmark (not a test): snapshots per second at 640x480, 2x supersampled, including PNG
// encoding, on one core (llvmpipe limited to one thread). Run: build/amrtwin_bench_render [frames]
#include <chrono>
#include <cstdio>
#include <cstdlib>

#include "io/embedded.h"
#include "render/offscreen_renderer.h"
#include "scenario/scenario.h"

int main(int argc, char** argv) {
  setenv("LP_NUM_THREADS", "1", 1);
  const int frames = argc > 1 ? std::atoi(argv[1]) : 200;
  const amr::Scenario sc = amr::loadScenario(amr::kDefaultScenario);
  amr::Scene scene;
  scene.robot = &sc.run.robot;
  scene.waypoints_m = sc.route.waypoints_m;
  amr::Polyline path;
  path.points_m = sc.route.waypoints_m;
  scene.paths.push_back(path);
  amr::OffscreenRenderer renderer;
  amr::Image img;
  const char* out = "/tmp/amrtwin_bench_render.png";
  for (int k = 0; k < 5; ++k)
    renderer.render(scene, amr::obliqueView({0.5, 0.5, 0}, 1.5, 640, 480), img);  // JIT warm-up
  const auto t0 = std::chrono::steady_clock::now();
  for (int k = 0; k < frames; ++k) {
    const double s = k * 4.0 / frames;
    scene.robots = {{s < 1 ? s : 1.0,
                     s < 1 ? 0.0 : std::min(1.0, s - 1),
                     0.3 * k,
                     {0.1 * k, 0.1 * k, 0.1 * k, 0.1 * k}}};
    renderer.render(
        scene, amr::obliqueView({scene.robots[0].x_m, scene.robots[0].y_m, 0.05}, 1.1, 640, 480),
        img);
    amr::writePng(img, out);
  }
  const double sec = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::printf(
      "%d snapshots 640x480 (2x supersampled) with PNG encoding in %.3f s: %.1f per second, %.2f "
      "ms each\n",
      frames, sec, frames / sec, 1e3 * sec / frames);
  return 0;
}
