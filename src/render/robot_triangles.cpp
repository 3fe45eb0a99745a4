#include "render/robot_triangles.h"

#include <algorithm>
#include <cmath>

#include "common/angles.h"

namespace amr {
namespace {

// The sphere's rings from pole to pole.
constexpr int kSphereStacks = 16;
// Every eighth quad of a wheel's tread is this much lighter: the wheel's spin shows.
constexpr int kStripeEvery = 8;
constexpr double kStripeShade = 2.2;
// A cylinder's caps are lighter than its tread: the wheel's face reads as one.
constexpr double kCapShade = 1.6;

// Writes a shape's vertices into a batch, from the shape's frame to the world's.
class Shaper {
 public:
  Shaper(TriangleBatch& b, const Eigen::Isometry3d& X_WS) : b_(b), X_(X_WS), R_(X_WS.linear()) {}
  void colour(const Eigen::Vector4d& rgba) { rgba_ = rgba; }
  // The vertex at `p` (shape frame) with normal `n` (normalised here) in the current colour.
  std::uint32_t vertex(const Eigen::Vector3d& p, const Eigen::Vector3d& n) {
    const Eigen::Vector3d p_W = X_ * p, n_W = (R_ * n).normalized();
    b_.xyz.insert(b_.xyz.end(), {float(p_W.x()), float(p_W.y()), float(p_W.z())});
    b_.normal.insert(b_.normal.end(), {float(n_W.x()), float(n_W.y()), float(n_W.z())});
    b_.rgba.insert(b_.rgba.end(),
                   {float(rgba_[0]), float(rgba_[1]), float(rgba_[2]), float(rgba_[3])});
    return static_cast<std::uint32_t>(b_.vertices() - 1);
  }
  void triangle(std::uint32_t a, std::uint32_t b, std::uint32_t c) {
    b_.index.insert(b_.index.end(), {a, b, c});
  }
  // GL_QUAD_STRIP's quads of the vertex pairs first, first + 2, …: (a_i, b_i, b_i+1, a_i+1),
  // wound as GL winds them (two-sided lighting lights the side the winding says is in front).
  void quadStrip(std::uint32_t first, int quads) {
    for (int i = 0; i < quads; ++i) {
      const std::uint32_t a = first + 2 * static_cast<std::uint32_t>(i);
      triangle(a, a + 1, a + 3);
      triangle(a, a + 3, a + 2);
    }
  }

 private:
  TriangleBatch& b_;
  Eigen::Isometry3d X_;
  Eigen::Matrix3d R_;
  Eigen::Vector4d rgba_{1, 1, 1, 1};
};

void box(Shaper& s, const Eigen::Vector3d& size) {
  const double x = 0.5 * size.x(), y = 0.5 * size.y(), z = 0.5 * size.z();
  const double v[8][3] = {{-x, -y, -z}, {x, -y, -z}, {x, y, -z}, {-x, y, -z},
                          {-x, -y, z},  {x, -y, z},  {x, y, z},  {-x, y, z}};
  const int face[6][4] = {{0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4},
                          {2, 3, 7, 6}, {1, 2, 6, 5}, {3, 0, 4, 7}};
  const double n[6][3] = {{0, 0, -1}, {0, 0, 1}, {0, -1, 0}, {0, 1, 0}, {1, 0, 0}, {-1, 0, 0}};
  for (int f = 0; f < 6; ++f) {
    std::uint32_t q[4];
    for (int k = 0; k < 4; ++k)
      q[k] = s.vertex(Eigen::Vector3d(v[face[f][k]]), Eigen::Vector3d(n[f]));
    s.triangle(q[0], q[1], q[2]);
    s.triangle(q[0], q[2], q[3]);
  }
}

void cylinder(Shaper& s, double r, double len, const Eigen::Vector4d& rgba) {
  const double h = 0.5 * len;
  const auto& circle = unitCircle();
  std::uint32_t first = 0;
  for (int i = 0; i <= kCircleSegments; ++i) {
    const double shade = (i % kStripeEvery == 0) ? kStripeShade : 1.0;
    Eigen::Vector4d c = rgba;
    for (int k = 0; k < 3; ++k) c[k] = std::min(1.0, rgba[k] * shade + 0.05 * (shade - 1));
    s.colour(c);
    const Eigen::Vector2d& u = circle[static_cast<size_t>(i)];
    const Eigen::Vector3d n(u.x(), u.y(), 0);
    const std::uint32_t a = s.vertex({r * u.x(), r * u.y(), -h}, n);
    s.vertex({r * u.x(), r * u.y(), h}, n);
    if (i == 0) first = a;
  }
  s.quadStrip(first, kCircleSegments);
  Eigen::Vector4d cap = rgba;
  cap.head<3>() *= kCapShade;
  s.colour(cap);
  for (double side : {-1.0, 1.0}) {  // fans about the cap's centre, each wound facing out
    const Eigen::Vector3d n(0, 0, side);
    const std::uint32_t centre = s.vertex({0, 0, side * h}, n);
    for (int i = 0; i <= kCircleSegments; ++i) {
      const Eigen::Vector2d& u = circle[static_cast<size_t>(i)];
      s.vertex({r * u.x(), side * r * u.y(), side * h}, n);
      if (i > 0) s.triangle(centre, centre + static_cast<std::uint32_t>(i), centre + 1 + i);
    }
  }
}

void sphere(Shaper& s, double r) {
  const auto& circle = unitCircle();
  for (int k = 0; k < kSphereStacks; ++k) {
    const double p0 = kPi * (-0.5 + double(k) / kSphereStacks),
                 p1 = kPi * (-0.5 + double(k + 1) / kSphereStacks);
    std::uint32_t first = 0;
    for (int i = 0; i <= kCircleSegments; ++i) {
      const Eigen::Vector2d& u = circle[static_cast<size_t>(i)];
      for (double p : {p0, p1}) {
        const Eigen::Vector3d n(std::cos(p) * u.x(), std::cos(p) * u.y(), std::sin(p));
        const std::uint32_t v = s.vertex(r * n, n);
        if (i == 0 && p == p0) first = v;
      }
    }
    s.quadStrip(first, kCircleSegments);
  }
}

void mesh(Shaper& s, const TriangleMesh& m, const Eigen::Vector3d& scale) {
  for (size_t i = 0; i + 2 < m.positions.size(); i += 3) {
    std::uint32_t t[3];
    for (size_t k = 0; k < 3; ++k)
      t[k] = s.vertex(m.positions[i + k].cast<double>().cwiseProduct(scale),
                      m.normals[i + k].cast<double>().cwiseQuotient(scale));
    s.triangle(t[0], t[1], t[2]);
  }
}

Eigen::Isometry3d isometry(const Pose& p) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = p.q.toRotationMatrix();
  X.translation() = p.p;
  return X;
}

}  // namespace

void TriangleBatch::clear() {
  xyz.clear();
  normal.clear();
  rgba.clear();
  index.clear();
}

const TriangleMesh& MeshCache::get(const std::string& path) {
  auto it = meshes_.find(path);
  if (it == meshes_.end()) it = meshes_.emplace(path, loadMesh(path)).first;
  return it->second;
}

const std::vector<Eigen::Vector2d>& unitCircle() {
  static const std::vector<Eigen::Vector2d> circle = [] {
    std::vector<Eigen::Vector2d> c;
    for (int i = 0; i <= kCircleSegments; ++i) {
      const double a = 2 * kPi * i / kCircleSegments;
      c.emplace_back(std::cos(a), std::sin(a));
    }
    return c;
  }();
  return circle;
}

void appendRobot(TriangleBatch& batch, const RobotModel& robot, const RobotPose& pose,
                 MeshCache& meshes, const Eigen::Vector4d* tint) {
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
    for (const Shape& shape : l.visuals) {
      Shaper s(batch, X_WL * isometry(shape.origin));
      const Eigen::Vector4d rgba = tint ? *tint : shape.rgba;
      s.colour(rgba);
      switch (shape.type) {
        case ShapeType::Box:
          box(s, shape.box_size_m);
          break;
        case ShapeType::Cylinder:
          cylinder(s, shape.radius_m, shape.length_m, rgba);
          break;
        case ShapeType::Sphere:
          sphere(s, shape.radius_m);
          break;
        case ShapeType::Mesh:
          mesh(s, meshes.get(shape.mesh_file), shape.mesh_scale);
          break;
      }
    }
  }
}

}  // namespace amr
