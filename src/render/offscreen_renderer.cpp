#include "render/offscreen_renderer.h"

#define GL_GLEXT_PROTOTYPES  // glBlendFuncSeparate (OpenGL 1.4)
#include <GL/osmesa.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <climits>
#include <cmath>
#include <optional>
#include <vector>

#include "render/floor_checker.h"
#include "render/robot_triangles.h"

namespace amr {
namespace {

// The waypoints: discs of this radius [m], just above the paths.
constexpr double kWaypointRadius_m = 0.035;

// The paths and the waypoints, unlit, opaque, just above the floor (painted under them later).
void drawFloorMarks(const Scene& scene, double ss) {
  glDisable(GL_LIGHTING);
  std::vector<float> line;
  glEnableClientState(GL_VERTEX_ARRAY);
  for (const Polyline& p : scene.paths) {
    line.clear();
    for (const auto& q : p.points_m) line.insert(line.end(), {float(q.x()), float(q.y()), 0.003f});
    glLineWidth(static_cast<float>(p.width_px * ss));
    glColor3d(p.rgb[0], p.rgb[1], p.rgb[2]);
    glVertexPointer(3, GL_FLOAT, 0, line.data());
    glDrawArrays(GL_LINE_STRIP, 0, static_cast<GLsizei>(p.points_m.size()));
  }
  glDisableClientState(GL_VERTEX_ARRAY);
  glColor3d(kWaypointRgb[0], kWaypointRgb[1], kWaypointRgb[2]);  // waypoints: orange discs
  for (const auto& w : scene.waypoints_m) {
    glBegin(GL_TRIANGLE_FAN);
    glVertex3d(w.x(), w.y(), 0.004);
    for (const Eigen::Vector2d& u : unitCircle())
      glVertex3d(w.x() + kWaypointRadius_m * u.x(), w.y() + kWaypointRadius_m * u.y(), 0.004);
    glEnd();
  }
  glEnable(GL_LIGHTING);
}

// The closed shapes' far sides culled (half their triangles: llvmpipe's cost is per triangle as
// much as per pixel), the meshes' triangles drawn from both sides.
void drawBatch(const TriangleBatch& b) {
  if (b.index.empty() && b.mesh_index.empty()) return;
  glEnableClientState(GL_VERTEX_ARRAY);
  glEnableClientState(GL_NORMAL_ARRAY);
  glEnableClientState(GL_COLOR_ARRAY);
  glVertexPointer(3, GL_FLOAT, 0, b.xyz.data());
  glNormalPointer(GL_FLOAT, 0, b.normal.data());
  glColorPointer(4, GL_FLOAT, 0, b.rgba.data());
  glEnable(GL_CULL_FACE);
  glCullFace(GL_BACK);
  for (const auto* index : {&b.index, &b.mesh_index}) {
    if (!index->empty())
      glDrawElements(GL_TRIANGLES, static_cast<GLsizei>(index->size()), GL_UNSIGNED_INT,
                     index->data());
    glDisable(GL_CULL_FACE);
  }
  glDisableClientState(GL_COLOR_ARRAY);
  glDisableClientState(GL_NORMAL_ARRAY);
  glDisableClientState(GL_VERTEX_ARRAY);
}

// Premultiplied RGBA `layer` over RGB `behind`, n pixels, into `out` (`kOutStep` bytes a pixel:
// 3 for RGB, 4 for the layer itself).
template <int kOutStep>
void compositeRow(const std::uint8_t* layer, const std::uint8_t* behind, std::uint8_t* out, int n) {
  for (int x = 0; x < n; ++x, layer += 4, behind += 3, out += kOutStep) {
    const int clear = 255 - layer[3];  // most pixels: the floor's (255) or a solid robot's (0)
    for (int c = 0; c < 3; ++c)        // a premultiplied colour rounds to at most 1 over its alpha
      out[c] = clear == 255 ? behind[c]
               : clear == 0 ? layer[c]
                            : static_cast<std::uint8_t>(
                                  std::min(255, layer[c] + (clear * behind[c] + 127) / 255));
  }
}

}  // namespace

struct OffscreenRenderer::Impl {
  OSMesaContext ctx = nullptr;
  int ss = 2;
  int width = 0, height = 0;  // of the bound buffer
  std::vector<unsigned char> buffer;
  std::vector<int> accumulator;  // one output row of sums
  MeshCache meshes;
  TriangleBatch batch;               // this frame's robots, reused
  std::vector<std::uint8_t> behind;  // a row of the floor's picture

  // Lays the drawn layer in `buffer` over the backdrop or the floor, row by row: into `out`'s RGB
  // (the picture, when not supersampled), else in place.
  void composite(const Scene& scene, const Eigen::Matrix4d& clip_from_world, Image* out) {
    const std::optional<FloorChecker> floor =
        scene.backdrop ? std::nullopt
                       : std::optional<FloorChecker>(std::in_place, clip_from_world, width, height,
                                                     floorSquare(scene));
    behind.resize(static_cast<size_t>(width) * 3);
    for (int y = 0; y < height; ++y) {  // GL's rows bottom-up, an Image's top-down
      const std::uint8_t* bg = behind.data();
      if (floor)
        floor->row(y, behind.data());
      else
        bg = scene.backdrop->at(0, height - 1 - y);
      std::uint8_t* layer = &buffer[static_cast<size_t>(y) * width * 4];
      if (out)
        compositeRow<3>(layer, bg, &out->rgb[static_cast<size_t>(height - 1 - y) * width * 3],
                        width);
      else
        compositeRow<4>(layer, bg, layer, width);
    }
  }
};

OffscreenRenderer::OffscreenRenderer(int supersample) : impl_(std::make_unique<Impl>()) {
  impl_->ss = supersample;
  impl_->ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, nullptr);
  if (!impl_->ctx)
    throw RenderError("OSMesa could not create a GL context (is libosmesa6 installed?)");
}

OffscreenRenderer::~OffscreenRenderer() {
  if (impl_->ctx) OSMesaDestroyContext(impl_->ctx);
}

void OffscreenRenderer::render(const Scene& scene, const Camera& cam, Image& img) {
  if (cam.width_px <= 0 || cam.height_px <= 0)
    throw RenderError("image size must be positive, got " + std::to_string(cam.width_px) + "x" +
                      std::to_string(cam.height_px));
  GLint max_w = 0, max_h = 0;
  OSMesaGetIntegerv(OSMESA_MAX_WIDTH, &max_w);
  OSMesaGetIntegerv(OSMESA_MAX_HEIGHT, &max_h);
  // Compared before multiplying: width × supersample must not overflow an int.
  const int ss = impl_->ss;
  const int fit_w = (max_w > 0 ? max_w : INT_MAX) / ss, fit_h = (max_h > 0 ? max_h : INT_MAX) / ss;
  if (cam.width_px > fit_w || cam.height_px > fit_h)
    throw RenderError("OSMesa cannot draw " + std::to_string(cam.width_px) + "x" +
                      std::to_string(cam.height_px) + " (with " + std::to_string(ss) +
                      "x supersampling; the limit is " + std::to_string(fit_w) + "x" +
                      std::to_string(fit_h) + ")");
  const int W = cam.width_px * ss, H = cam.height_px * ss;
  // Binding a new size reallocates the depth buffer; another renderer on this thread (the
  // video's overview patch and its views) made its own context current.
  const bool resized = W != impl_->width || H != impl_->height;
  if (resized || OSMesaGetCurrentContext() != impl_->ctx) {
    if (resized) impl_->buffer.assign(static_cast<size_t>(W) * H * 4, 0);
    if (!OSMesaMakeCurrent(impl_->ctx, impl_->buffer.data(), GL_UNSIGNED_BYTE, W, H))
      throw RenderError("OSMesa could not make its context current for a " + std::to_string(W) +
                        "x" + std::to_string(H) + " buffer");
    impl_->width = W;
    impl_->height = H;
  }
  glViewport(0, 0, W, H);
  // A layer over the floor painted later: transparent where nothing is drawn, its colours
  // premultiplied by their opacity (composite() lays it over the floor or the backdrop).
  glClearColor(0, 0, 0, 0);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glMatrixMode(GL_PROJECTION);
  const Eigen::Matrix4d P = cam.projection(), V = cam.view();
  glLoadMatrixd(P.data());
  glMatrixMode(GL_MODELVIEW);
  glLoadMatrixd(V.data());
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  const GLfloat dir[] = {0.35f, 0.55f, 1.0f, 0.0f}, ambient[] = {0.38f, 0.38f, 0.38f, 1.0f},
                diffuse[] = {0.70f, 0.70f, 0.70f, 1.0f};
  glLightfv(GL_LIGHT0, GL_POSITION, dir);  // directional, in world axes (V is loaded)
  glLightfv(GL_LIGHT0, GL_AMBIENT, ambient);
  glLightfv(GL_LIGHT0, GL_DIFFUSE, diffuse);
  glEnable(GL_COLOR_MATERIAL);
  glColorMaterial(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE);
  glEnable(GL_NORMALIZE);
  glLightModeli(GL_LIGHT_MODEL_TWO_SIDE,
                GL_TRUE);  // meshes wound either way are lit on their visible side
  glShadeModel(GL_SMOOTH);

  if (scene.backdrop) {
    const Image& b = *scene.backdrop;
    if (b.width != W || b.height != H)
      throw RenderError("a backdrop of " + std::to_string(b.width) + "x" +
                        std::to_string(b.height) + " behind a " + std::to_string(W) + "x" +
                        std::to_string(H) + " frame");
  } else {
    drawFloorMarks(scene, ss);
  }
  if (scene.robot) {
    TriangleBatch& batch = impl_->batch;
    batch.clear();
    for (const RobotPose& r : scene.robots)
      appendRobot(batch, *scene.robot, r, impl_->meshes, nullptr, scene.circle_segments,
                  scene.mesh_triangles);
    drawBatch(batch);
    // Ghosts after the solids, blended over them and the floor, hiding nothing behind them.
    batch.clear();
    for (const GhostRobot& g : scene.ghosts) {
      const Eigen::Vector4d tint(g.rgb[0], g.rgb[1], g.rgb[2], g.opacity);
      appendRobot(batch, *scene.robot, g.pose, impl_->meshes, &tint, scene.circle_segments,
                  scene.mesh_triangles);
    }
    glEnable(GL_BLEND);
    // "Over" on premultiplied colours: a ghost of opacity a over the layer (c, A) gives
    // (a·ghost + (1 - a)·c, a + (1 - a)·A).
    glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
    glDepthMask(GL_FALSE);
    glDepthFunc(GL_LEQUAL);  // a ghost where the solid robot is tints it, not hides behind it
    drawBatch(batch);
    glDepthFunc(GL_LESS);
    glDepthMask(GL_TRUE);
    glDisable(GL_BLEND);
  }
  glFinish();

  // Over the floor or the backdrop; then a box filter of ss×ss blocks, row by row over contiguous
  // memory; GL rows run bottom-up, image rows top-down.
  img.width = cam.width_px;
  img.height = cam.height_px;
  img.rgb.resize(static_cast<size_t>(img.width) * img.height * 3);
  if (ss == 1) {
    impl_->composite(scene, P * V, &img);
    return;
  }
  impl_->composite(scene, P * V, nullptr);
  const size_t src_stride = static_cast<size_t>(W) * 4;
  if (ss == 2) {  // the default: a straight 2×2 average the compiler vectorises
    for (int y = 0; y < img.height; ++y) {
      const unsigned char* r0 = &impl_->buffer[static_cast<size_t>(H - 1 - 2 * y) * src_stride];
      const unsigned char* r1 = r0 - src_stride;
      unsigned char* dst = &img.rgb[static_cast<size_t>(y) * img.width * 3];
      for (int x = 0; x < img.width; ++x)
        for (int c = 0; c < 3; ++c)
          dst[3 * x + c] = static_cast<unsigned char>(
              (r0[8 * x + c] + r0[8 * x + 4 + c] + r1[8 * x + c] + r1[8 * x + 4 + c] + 2) >> 2);
    }
    return;
  }
  const int n = ss * ss;
  std::vector<int>& acc = impl_->accumulator;
  acc.assign(static_cast<size_t>(img.width) * 3, 0);
  for (int y = 0; y < img.height; ++y) {
    std::fill(acc.begin(), acc.end(), 0);
    for (int dy = 0; dy < ss; ++dy) {
      const unsigned char* src =
          &impl_->buffer[static_cast<size_t>(H - 1 - (y * ss + dy)) * src_stride];
      for (int x = 0; x < img.width; ++x)
        for (int dx = 0; dx < ss; ++dx, src += 4) {
          acc[3 * x] += src[0];
          acc[3 * x + 1] += src[1];
          acc[3 * x + 2] += src[2];
        }
    }
    unsigned char* dst = &img.rgb[static_cast<size_t>(y) * img.width * 3];
    for (size_t i = 0; i < acc.size(); ++i)
      dst[i] = static_cast<unsigned char>((acc[i] + n / 2) / n);
  }
}

Image OffscreenRenderer::render(const Scene& scene, const Camera& cam) {
  Image img;
  render(scene, cam, img);
  return img;
}

}  // namespace amr
