#include "render/offscreen_renderer.h"

#include <GL/osmesa.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <climits>
#include <cmath>
#include <vector>

#include "render/robot_triangles.h"

namespace amr {
namespace {

// The floor's squares, greys 0.86 and 0.80 (blue 2 % more), as the scene's light draws them: the
// ambient 0.2 + 0.38 and the directional 0.7 × 0.84 (its cosine to the floor's normal) scale them
// to 1.0 (clamped) and 0.93. The floor is flat and the light directional, so its shading is the
// same everywhere: it is drawn unlit, one quad with a 2×2 texture, where thousands of lit squares
// cost more than the rest of a video frame.
const std::uint8_t kFloorTexels[2][2][3] = {{{255, 255, 255}, {238, 238, 243}},
                                            {{238, 238, 243}, {255, 255, 255}}};
// The waypoints: discs of this radius [m], just above the paths.
constexpr double kWaypointRadius_m = 0.035;

GLuint floorTexture() {
  GLuint t = 0;
  glGenTextures(1, &t);
  glBindTexture(GL_TEXTURE_2D, t);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB8, 2, 2, 0, GL_RGB, GL_UNSIGNED_BYTE, kFloorTexels);
  for (GLenum f : {GL_TEXTURE_MIN_FILTER, GL_TEXTURE_MAG_FILTER})
    glTexParameteri(GL_TEXTURE_2D, f, GL_NEAREST);
  for (GLenum w : {GL_TEXTURE_WRAP_S, GL_TEXTURE_WRAP_T})
    glTexParameteri(GL_TEXTURE_2D, w, GL_REPEAT);
  return t;
}

// Draws the bound texture unlit over the quad with corners `lo` and `hi` (x, y at height z),
// texture coordinates `tlo` and `thi` at them.
void texturedQuad(const Eigen::Vector2d& lo, const Eigen::Vector2d& hi, double z,
                  const Eigen::Vector2d& tlo, const Eigen::Vector2d& thi) {
  glDisable(GL_LIGHTING);
  glEnable(GL_TEXTURE_2D);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
  glBegin(GL_QUADS);
  glTexCoord2d(tlo.x(), tlo.y());
  glVertex3d(lo.x(), lo.y(), z);
  glTexCoord2d(thi.x(), tlo.y());
  glVertex3d(hi.x(), lo.y(), z);
  glTexCoord2d(thi.x(), thi.y());
  glVertex3d(hi.x(), hi.y(), z);
  glTexCoord2d(tlo.x(), thi.y());
  glVertex3d(lo.x(), hi.y(), z);
  glEnd();
  glDisable(GL_TEXTURE_2D);
  glEnable(GL_LIGHTING);
}

void drawFloor(const Scene& scene, double ss, GLuint floor_texture) {
  Eigen::Vector2d c = Eigen::Vector2d::Zero();
  for (const auto& w : scene.waypoints_m) c += w / static_cast<double>(scene.waypoints_m.size());
  if (scene.floor_centre_m) c = *scene.floor_centre_m;
  const double tile = kFloorTile_m;
  const double n = std::ceil(scene.floor_extent_m / tile);
  // Whole squares on the world's grid, so the floor's pattern is the same wherever it is
  // centred: a texel a square, texture coordinates of the world's.
  const Eigen::Vector2d corner = (c / tile).array().floor() * tile, lo = corner.array() - n * tile,
                        hi = corner.array() + n * tile;
  glBindTexture(GL_TEXTURE_2D, floor_texture);
  texturedQuad(lo, hi, 0, lo / (2 * tile), hi / (2 * tile));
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

void drawBatch(const TriangleBatch& b) {
  if (b.index.empty()) return;
  glEnableClientState(GL_VERTEX_ARRAY);
  glEnableClientState(GL_NORMAL_ARRAY);
  glEnableClientState(GL_COLOR_ARRAY);
  glVertexPointer(3, GL_FLOAT, 0, b.xyz.data());
  glNormalPointer(GL_FLOAT, 0, b.normal.data());
  glColorPointer(4, GL_FLOAT, 0, b.rgba.data());
  glDrawElements(GL_TRIANGLES, static_cast<GLsizei>(b.index.size()), GL_UNSIGNED_INT,
                 b.index.data());
  glDisableClientState(GL_COLOR_ARRAY);
  glDisableClientState(GL_NORMAL_ARRAY);
  glDisableClientState(GL_VERTEX_ARRAY);
}

}  // namespace

struct OffscreenRenderer::Impl {
  OSMesaContext ctx = nullptr;
  int ss = 2;
  int width = 0, height = 0;  // of the bound buffer
  std::vector<unsigned char> buffer;
  std::vector<int> accumulator;  // one output row of sums
  MeshCache meshes;
  TriangleBatch batch;  // this frame's robots, reused
  GLuint floor_texture = 0;
  // The backdrop as last uploaded, and its texture: uploaded again only when it changes.
  std::vector<std::uint8_t> backdrop_rgb;
  GLuint backdrop_texture = 0;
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
  if (W != impl_->width || H != impl_->height) {  // binding a buffer reallocates the depth buffer
    impl_->buffer.assign(static_cast<size_t>(W) * H * 4, 0);
    if (!OSMesaMakeCurrent(impl_->ctx, impl_->buffer.data(), GL_UNSIGNED_BYTE, W, H))
      throw RenderError("OSMesa could not make its context current for a " + std::to_string(W) +
                        "x" + std::to_string(H) + " buffer");
    impl_->width = W;
    impl_->height = H;
  }
  if (!impl_->floor_texture) {
    impl_->floor_texture = floorTexture();
    glGenTextures(1, &impl_->backdrop_texture);
  }
  glViewport(0, 0, W, H);
  glClearColor(0.93f, 0.95f, 0.98f, 1.0f);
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

  if (!scene.backdrop) {
    drawFloor(scene, ss, impl_->floor_texture);
  } else {
    const Image& b = *scene.backdrop;
    if (b.width != W || b.height != H)
      throw RenderError("a backdrop of " + std::to_string(b.width) + "x" +
                        std::to_string(b.height) + " behind a " + std::to_string(W) + "x" +
                        std::to_string(H) + " frame");
    glBindTexture(GL_TEXTURE_2D, impl_->backdrop_texture);
    if (b.rgb != impl_->backdrop_rgb) {
      impl_->backdrop_rgb = b.rgb;
      glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
      glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB8, W, H, 0, GL_RGB, GL_UNSIGNED_BYTE, b.rgb.data());
      for (GLenum f : {GL_TEXTURE_MIN_FILTER, GL_TEXTURE_MAG_FILTER})
        glTexParameteri(GL_TEXTURE_2D, f, GL_NEAREST);  // a texel a pixel: its centre's
    }
    // Over the whole buffer, behind everything and no depth written; the image's first row at
    // the top.
    glDisable(GL_DEPTH_TEST);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    texturedQuad({-1, -1}, {1, 1}, 0, {0, 1}, {1, 0});
    glMatrixMode(GL_PROJECTION);
    glLoadMatrixd(P.data());
    glMatrixMode(GL_MODELVIEW);
    glLoadMatrixd(V.data());
    glEnable(GL_DEPTH_TEST);
  }
  if (scene.robot) {
    TriangleBatch& batch = impl_->batch;
    batch.clear();
    for (const RobotPose& r : scene.robots) appendRobot(batch, *scene.robot, r, impl_->meshes);
    drawBatch(batch);
    // Ghosts after the solids, blended over them and the floor, hiding nothing behind them.
    batch.clear();
    for (const GhostRobot& g : scene.ghosts) {
      const Eigen::Vector4d tint(g.rgb[0], g.rgb[1], g.rgb[2], g.opacity);
      appendRobot(batch, *scene.robot, g.pose, impl_->meshes, &tint);
    }
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glDepthMask(GL_FALSE);
    glDepthFunc(GL_LEQUAL);  // a ghost where the solid robot is tints it, not hides behind it
    drawBatch(batch);
    glDepthFunc(GL_LESS);
    glDepthMask(GL_TRUE);
    glDisable(GL_BLEND);
  }
  glFinish();

  // Box filter ss×ss blocks, row by row over contiguous memory; GL rows run bottom-up, image rows
  // top-down.
  img.width = cam.width_px;
  img.height = cam.height_px;
  img.rgb.resize(static_cast<size_t>(img.width) * img.height * 3);
  const size_t src_stride = static_cast<size_t>(W) * 4;
  if (ss == 1) {  // no filter: each row's RGB of its RGBA
    for (int y = 0; y < img.height; ++y) {
      const unsigned char* src = &impl_->buffer[static_cast<size_t>(H - 1 - y) * src_stride];
      unsigned char* dst = &img.rgb[static_cast<size_t>(y) * img.width * 3];
      for (int x = 0; x < img.width; ++x)
        for (int c = 0; c < 3; ++c) dst[3 * x + c] = src[4 * x + c];
    }
    return;
  }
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
