// Headless rendering with OSMesa (Mesa's software rasteriser): no display, no GPU. The only code
// that includes GL. Anti-aliased by supersampling: each frame is drawn at `supersample`× the size
// and box-filtered down.
#pragma once

#include <memory>
#include <stdexcept>

#include "render/camera.h"
#include "render/image.h"
#include "render/scene.h"

namespace amr {

struct RenderError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

class OffscreenRenderer {
 public:
  explicit OffscreenRenderer(int supersample = 2);  // throws RenderError without a GL context
  ~OffscreenRenderer();
  OffscreenRenderer(const OffscreenRenderer&) = delete;
  OffscreenRenderer& operator=(const OffscreenRenderer&) = delete;

  // Throws RenderError when the context cannot draw at that size. The second form reuses `out`'s
  // memory: a fresh 1 MB image a frame costs more in page faults than the drawing.
  Image render(const Scene& scene, const Camera& camera);
  void render(const Scene& scene, const Camera& camera, Image& out);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace amr
