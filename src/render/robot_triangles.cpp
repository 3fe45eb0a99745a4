#include "render/robot_triangles.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "common/angles.h"
#include "render/mesh_decimation.h"

namespace amr {
namespace {

// The sphere's rings from pole to pole.
constexpr int kSphereStacks = 16;
// Every eighth quad of a wheel's tread is this much lighter: the wheel's spin shows.
constexpr int kStripeEvery = 8;
constexpr double kStripeShade = 2.2;
// A cylinder's caps are lighter than its tread: the wheel's face reads as one.
constexpr double kCapShade = 1.6;

// A circle of `segments` of unitCircle()'s: its points i = 0 … segments, every kCircleSegments /
// segments'th of the table.
class Circle {
 public:
  explicit Circle(int segments) : segments_(segments), stride_(kCircleSegments / segments) {}
  int segments() const { return segments_; }
  const Eigen::Vector2d& operator[](int i) const {
    return unitCircle()[static_cast<size_t>(i * stride_)];
  }
  // The table's index of point i: the stripes stay at the same angles at every count.
  int tableIndex(int i) const { return i * stride_; }

 private:
  int segments_, stride_;
};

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
  // A closed shape's triangle, counter-clockwise seen from outside.
  void triangle(std::uint32_t a, std::uint32_t b, std::uint32_t c) {
    b_.index.insert(b_.index.end(), {a, b, c});
  }
  void meshTriangle(std::uint32_t a, std::uint32_t b, std::uint32_t c) {
    b_.mesh_index.insert(b_.mesh_index.end(), {a, b, c});
  }
  // The quads between vertex pairs (a_i, b_i) at first + 2i, i = 0 … quads, where a_i → a_i+1
  // runs counter-clockwise seen from outside and b_i lies beyond a_i the same way for every i
  // (a band: a_i below b_i, the circle counter-clockwise seen from above).
  void band(std::uint32_t first, int quads) {
    for (int i = 0; i < quads; ++i) {
      const std::uint32_t a = first + 2 * static_cast<std::uint32_t>(i);
      triangle(a, a + 2, a + 3);
      triangle(a, a + 3, a + 1);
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

void cylinder(Shaper& s, double r, double len, const Eigen::Vector4d& rgba, const Circle& circle) {
  const double h = 0.5 * len;
  const int segments = circle.segments();
  std::uint32_t first = 0;
  for (int i = 0; i <= segments; ++i) {
    const double shade = (circle.tableIndex(i) % kStripeEvery == 0) ? kStripeShade : 1.0;
    Eigen::Vector4d c = rgba;
    for (int k = 0; k < 3; ++k) c[k] = std::min(1.0, rgba[k] * shade + 0.05 * (shade - 1));
    s.colour(c);
    const Eigen::Vector2d& u = circle[i];
    const Eigen::Vector3d n(u.x(), u.y(), 0);
    const std::uint32_t a = s.vertex({r * u.x(), r * u.y(), -h}, n);
    s.vertex({r * u.x(), r * u.y(), h}, n);
    if (i == 0) first = a;
  }
  s.band(first, segments);
  Eigen::Vector4d cap = rgba;
  cap.head<3>() *= kCapShade;
  s.colour(cap);
  for (double side : {-1.0, 1.0}) {  // fans about the cap's centre, each wound facing out
    const Eigen::Vector3d n(0, 0, side);
    const std::uint32_t centre = s.vertex({0, 0, side * h}, n);
    for (int i = 0; i <= segments; ++i) {
      const Eigen::Vector2d& u = circle[i];
      s.vertex({r * u.x(), side * r * u.y(), side * h}, n);
      if (i > 0) s.triangle(centre, centre + static_cast<std::uint32_t>(i), centre + 1 + i);
    }
  }
}

void sphere(Shaper& s, double r, const Circle& circle) {
  for (int k = 0; k < kSphereStacks; ++k) {
    const double p0 = kPi * (-0.5 + double(k) / kSphereStacks),
                 p1 = kPi * (-0.5 + double(k + 1) / kSphereStacks);
    std::uint32_t first = 0;
    for (int i = 0; i <= circle.segments(); ++i) {
      const Eigen::Vector2d& u = circle[i];
      for (double p : {p0, p1}) {
        const Eigen::Vector3d n(std::cos(p) * u.x(), std::cos(p) * u.y(), std::sin(p));
        const std::uint32_t v = s.vertex(r * n, n);
        if (i == 0 && p == p0) first = v;
      }
    }
    s.band(first, circle.segments());
  }
}

void mesh(Shaper& s, const TriangleMesh& m, const Eigen::Vector3d& scale) {
  for (size_t i = 0; i + 2 < m.positions.size(); i += 3) {
    std::uint32_t t[3];
    for (size_t k = 0; k < 3; ++k)
      t[k] = s.vertex(m.positions[i + k].cast<double>().cwiseProduct(scale),
                      m.normals[i + k].cast<double>().cwiseQuotient(scale));
    s.meshTriangle(t[0], t[1], t[2]);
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
  mesh_index.clear();
}

const TriangleMesh& MeshCache::get(const std::string& path, std::size_t triangle_budget) {
  const auto key = std::make_pair(path, triangle_budget);
  auto it = meshes_.find(key);
  if (it == meshes_.end()) {
    TriangleMesh m = triangle_budget ? decimatedMesh(get(path), triangle_budget) : loadMesh(path);
    it = meshes_.emplace(key, std::move(m)).first;
  }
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
                 MeshCache& meshes, const Eigen::Vector4d* tint, int circle_segments,
                 std::size_t mesh_triangles) {
  if (circle_segments <= 0 || kCircleSegments % circle_segments)
    throw std::invalid_argument("a circle of " + std::to_string(circle_segments) +
                                " segments: not a divisor of " + std::to_string(kCircleSegments));
  const Circle circle(circle_segments);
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
      // A solid robot is opaque whatever its material's alpha: the renderer blends only ghosts.
      const Eigen::Vector4d rgba =
          tint ? *tint : Eigen::Vector4d(shape.rgba.x(), shape.rgba.y(), shape.rgba.z(), 1.0);
      s.colour(rgba);
      switch (shape.type) {
        case ShapeType::Box:
          box(s, shape.box_size_m);
          break;
        case ShapeType::Cylinder:
          cylinder(s, shape.radius_m, shape.length_m, rgba, circle);
          break;
        case ShapeType::Sphere:
          sphere(s, shape.radius_m, circle);
          break;
        case ShapeType::Mesh:
          mesh(s, meshes.get(shape.mesh_file, mesh_triangles), shape.mesh_scale);
          break;
      }
    }
  }
}

}  // namespace amr
