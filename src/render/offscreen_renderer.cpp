#include "render/offscreen_renderer.h"

#define GL_GLEXT_PROTOTYPES  // glWindowPos (GL 1.4), which libOSMesa exports
#include <GL/osmesa.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <climits>
#include <cmath>
#include <map>
#include <vector>

#include "common/angles.h"
#include "urdf/mesh_loader.h"

namespace amr {
namespace {

constexpr int kSegments = 32;

void box(const Eigen::Vector3d& size) {
  const double x = 0.5 * size.x(), y = 0.5 * size.y(), z = 0.5 * size.z();
  const double v[8][3] = {{-x, -y, -z}, {x, -y, -z}, {x, y, -z}, {-x, y, -z},
                          {-x, -y, z},  {x, -y, z},  {x, y, z},  {-x, y, z}};
  const int face[6][4] = {{0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4},
                          {2, 3, 7, 6}, {1, 2, 6, 5}, {3, 0, 4, 7}};
  const double n[6][3] = {{0, 0, -1}, {0, 0, 1}, {0, -1, 0}, {0, 1, 0}, {1, 0, 0}, {-1, 0, 0}};
  glBegin(GL_QUADS);
  for (int f = 0; f < 6; ++f) {
    glNormal3dv(n[f]);
    for (int k = 0; k < 4; ++k) glVertex3dv(v[face[f][k]]);
  }
  glEnd();
}

void cylinder(double r, double len, const Eigen::Vector4d& rgba) {
  const double h = 0.5 * len;
  glBegin(GL_QUAD_STRIP);
  for (int i = 0; i <= kSegments; ++i) {
    const double a = 2 * kPi * i / kSegments;
    // A light stripe on the tread makes the wheel's spin visible.
    const double shade = (i % 8 == 0) ? 2.2 : 1.0;
    glColor4d(std::min(1.0, rgba[0] * shade + 0.05 * (shade - 1)),
              std::min(1.0, rgba[1] * shade + 0.05 * (shade - 1)),
              std::min(1.0, rgba[2] * shade + 0.05 * (shade - 1)), rgba[3]);
    glNormal3d(std::cos(a), std::sin(a), 0);
    glVertex3d(r * std::cos(a), r * std::sin(a), -h);
    glVertex3d(r * std::cos(a), r * std::sin(a), h);
  }
  glEnd();
  glColor4d(rgba[0] * 1.6, rgba[1] * 1.6, rgba[2] * 1.6, rgba[3]);
  for (double side : {-1.0, 1.0}) {
    glBegin(GL_TRIANGLE_FAN);
    glNormal3d(0, 0, side);
    glVertex3d(0, 0, side * h);
    for (int i = 0; i <= kSegments; ++i) {
      const double a = side * 2 * kPi * i / kSegments;
      glVertex3d(r * std::cos(a), r * std::sin(a), side * h);
    }
    glEnd();
  }
}

void sphere(double r) {
  const int stacks = 16;
  for (int s = 0; s < stacks; ++s) {
    const double p0 = kPi * (-0.5 + double(s) / stacks), p1 = kPi * (-0.5 + double(s + 1) / stacks);
    glBegin(GL_QUAD_STRIP);
    for (int i = 0; i <= kSegments; ++i) {
      const double a = 2 * kPi * i / kSegments;
      for (double p : {p0, p1}) {
        const double nx = std::cos(p) * std::cos(a), ny = std::cos(p) * std::sin(a),
                     nz = std::sin(p);
        glNormal3d(nx, ny, nz);
        glVertex3d(r * nx, r * ny, r * nz);
      }
    }
    glEnd();
  }
}

// Meshes are read once per renderer, on first use.
class MeshCache {
 public:
  const TriangleMesh& get(const std::string& path) {
    auto it = meshes_.find(path);
    if (it == meshes_.end()) it = meshes_.emplace(path, loadMesh(path)).first;
    return it->second;
  }

 private:
  std::map<std::string, TriangleMesh> meshes_;
};

void mesh(const TriangleMesh& m, const Eigen::Vector3d& scale) {
  glBegin(GL_TRIANGLES);
  for (size_t i = 0; i < m.positions.size(); ++i) {
    glNormal3d(m.normals[i].x() / scale.x(), m.normals[i].y() / scale.y(),
               m.normals[i].z() / scale.z());
    glVertex3d(m.positions[i].x() * scale.x(), m.positions[i].y() * scale.y(),
               m.positions[i].z() * scale.z());
  }
  glEnd();
}

void multiply(const Eigen::Isometry3d& X) {
  const Eigen::Matrix4d M = X.matrix();
  glMultMatrixd(M.data());
}

Eigen::Isometry3d isometry(const Pose& p) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = p.q.toRotationMatrix();
  X.translation() = p.p;
  return X;
}

// A solid robot in its visuals' colours, or a ghost: every shape in `tint` (RGBA).
void drawRobot(const RobotModel& robot, const RobotPose& pose, MeshCache& meshes,
               const Eigen::Vector4d* tint = nullptr) {
  const RobotDescription& d = robot.description;
  Eigen::Isometry3d X_WB = Eigen::Isometry3d::Identity();
  X_WB.translation() =
      Eigen::Vector3d(pose.x_m, pose.y_m, robot.wheel_radius_m - robot.wheels[0].p_B_m.z());
  X_WB.linear() = Eigen::AngleAxisd(pose.yaw_rad, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  for (const LinkDesc& l : d.links) {
    Eigen::Isometry3d X_WL = X_WB * isometry(d.linkPoseInRoot(l.name));
    for (int k = 0; k < kWheels; ++k)
      if (robot.wheels[k].link == l.name)
        X_WL = X_WL * Eigen::AngleAxisd(pose.wheel_angle_rad[k], Eigen::Vector3d::UnitY());
    for (const Shape& s : l.visuals) {
      glPushMatrix();
      multiply(X_WL * isometry(s.origin));
      const Eigen::Vector4d rgba = tint ? *tint : s.rgba;
      glColor4d(rgba[0], rgba[1], rgba[2], rgba[3]);
      switch (s.type) {
        case ShapeType::Box:
          box(s.box_size_m);
          break;
        case ShapeType::Cylinder:
          cylinder(s.radius_m, s.length_m, rgba);
          break;
        case ShapeType::Sphere:
          sphere(s.radius_m);
          break;
        case ShapeType::Mesh:
          mesh(meshes.get(s.mesh_file), s.mesh_scale);
          break;
      }
      glPopMatrix();
    }
  }
}

void drawFloor(const Scene& scene, double ss) {
  Eigen::Vector2d c = Eigen::Vector2d::Zero();
  for (const auto& w : scene.waypoints_m) c += w / static_cast<double>(scene.waypoints_m.size());
  if (scene.floor_centre_m) c = *scene.floor_centre_m;
  const double tile = kFloorTile_m, e = scene.floor_extent_m;
  const int n = static_cast<int>(std::ceil(e / tile));
  // A square's shade by its world grid indices: the same wherever the floor is centred.
  const int parity = static_cast<int>(std::floor(c.x() / tile) + std::floor(c.y() / tile)) & 1;
  glNormal3d(0, 0, 1);
  glBegin(GL_QUADS);
  for (int i = -n; i < n; ++i)
    for (int j = -n; j < n; ++j) {
      const double g = ((i + j + parity) & 1) ? 0.80 : 0.86;
      glColor3d(g, g, g * 1.02);
      const double x = std::floor(c.x() / tile) * tile + i * tile,
                   y = std::floor(c.y() / tile) * tile + j * tile;
      glVertex3d(x, y, 0);
      glVertex3d(x + tile, y, 0);
      glVertex3d(x + tile, y + tile, 0);
      glVertex3d(x, y + tile, 0);
    }
  glEnd();
  glDisable(GL_LIGHTING);
  for (const Polyline& p : scene.paths) {
    glLineWidth(static_cast<float>(p.width_px * ss));
    glColor3d(p.rgb[0], p.rgb[1], p.rgb[2]);
    glBegin(GL_LINE_STRIP);
    for (const auto& q : p.points_m) glVertex3d(q.x(), q.y(), 0.003);
    glEnd();
  }
  glColor3d(kWaypointRgb[0], kWaypointRgb[1], kWaypointRgb[2]);  // waypoints: orange discs
  for (const auto& w : scene.waypoints_m) {
    glBegin(GL_TRIANGLE_FAN);
    glVertex3d(w.x(), w.y(), 0.004);
    for (int i = 0; i <= kSegments; ++i) {
      const double a = 2 * kPi * i / kSegments;
      glVertex3d(w.x() + 0.035 * std::cos(a), w.y() + 0.035 * std::sin(a), 0.004);
    }
    glEnd();
  }
  glEnable(GL_LIGHTING);
}

}  // namespace

struct OffscreenRenderer::Impl {
  OSMesaContext ctx = nullptr;
  int ss = 2;
  int width = 0, height = 0;  // of the bound buffer
  std::vector<unsigned char> buffer;
  std::vector<int> accumulator;  // one output row of sums
  MeshCache meshes;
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
    drawFloor(scene, ss);
  } else {
    const Image& b = *scene.backdrop;
    if (b.width != W || b.height != H)
      throw RenderError("a backdrop of " + std::to_string(b.width) + "x" +
                        std::to_string(b.height) + " behind a " + std::to_string(W) + "x" +
                        std::to_string(H) + " frame");
    glDisable(GL_DEPTH_TEST);  // behind everything, and no depth written
    glWindowPos2i(0, H);       // the image's rows top down from the buffer's top
    glPixelZoom(1.0f, -1.0f);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glDrawPixels(W, H, GL_RGB, GL_UNSIGNED_BYTE, b.rgb.data());
    glPixelZoom(1.0f, 1.0f);
    glEnable(GL_DEPTH_TEST);
  }
  if (scene.robot) {
    for (const RobotPose& r : scene.robots) drawRobot(*scene.robot, r, impl_->meshes);
    // Ghosts after the solids, blended over them and the floor, hiding nothing behind them.
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glDepthMask(GL_FALSE);
    glDepthFunc(GL_LEQUAL);  // a ghost where the solid robot is tints it, not hides behind it
    for (const GhostRobot& g : scene.ghosts) {
      const Eigen::Vector4d tint(g.rgb[0], g.rgb[1], g.rgb[2], g.opacity);
      drawRobot(*scene.robot, g.pose, impl_->meshes, &tint);
    }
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
