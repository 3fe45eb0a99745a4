#include "render/camera.h"

#include <algorithm>
#include <cmath>

#include "common/units.h"
#include "urdf/mesh_loader.h"

namespace amr {

Eigen::Matrix4d Camera::view() const {
  const Eigen::Vector3d up =
      kind == Kind::TopDown ? Eigen::Vector3d::UnitY() : Eigen::Vector3d::UnitZ();
  const Eigen::Vector3d f = (target_m - eye_m).normalized();
  const Eigen::Vector3d s = f.cross(up).normalized();
  const Eigen::Vector3d u = s.cross(f);
  Eigen::Matrix4d V = Eigen::Matrix4d::Identity();
  V.block<1, 3>(0, 0) = s.transpose();
  V.block<1, 3>(1, 0) = u.transpose();
  V.block<1, 3>(2, 0) = -f.transpose();
  V(0, 3) = -s.dot(eye_m);
  V(1, 3) = -u.dot(eye_m);
  V(2, 3) = f.dot(eye_m);
  return V;
}

Eigen::Matrix4d Camera::projection() const {
  const double aspect = static_cast<double>(width_px) / height_px;
  Eigen::Matrix4d P = Eigen::Matrix4d::Zero();
  if (kind == Kind::Perspective) {  // gluPerspective
    const double f = 1.0 / std::tan(degToRad(0.5 * fov_y_deg));
    P(0, 0) = f / aspect;
    P(1, 1) = f;
    P(2, 2) = (far_m + near_m) / (near_m - far_m);
    P(2, 3) = 2 * far_m * near_m / (near_m - far_m);
    P(3, 2) = -1;
  } else {  // glOrtho, symmetric
    const double t = top_down_half_height_m, r = t * aspect;
    P(0, 0) = 1 / r;
    P(1, 1) = 1 / t;
    P(2, 2) = -2 / (far_m - near_m);
    P(2, 3) = -(far_m + near_m) / (far_m - near_m);
    P(3, 3) = 1;
  }
  return P;
}

bool Camera::project(const Eigen::Vector3d& p, double& x, double& y) const {
  const Eigen::Vector4d clip = projection() * view() * p.homogeneous();
  if (clip.w() <= 0) return false;
  const Eigen::Vector3d ndc = clip.head<3>() / clip.w();
  x = 0.5 * (ndc.x() + 1.0) * width_px;
  y = 0.5 * (1.0 - ndc.y()) * height_px;
  return true;
}

Camera topDownFraming(const Eigen::Vector2d& lo, const Eigen::Vector2d& hi, int w, int h,
                      double margin) {
  Camera c;
  c.kind = Camera::Kind::TopDown;
  c.width_px = w;
  c.height_px = h;
  const Eigen::Vector2d mid = 0.5 * (lo + hi),
                        half = 0.5 * (hi - lo) + Eigen::Vector2d::Constant(margin);
  const double aspect = static_cast<double>(w) / h;
  c.top_down_half_height_m = std::max(half.y(), half.x() / aspect);
  c.target_m = {mid.x(), mid.y(), 0.0};
  c.eye_m = {mid.x(), mid.y(), 10.0};
  return c;
}

Camera obliqueView(const Eigen::Vector3d& target, double distance, int w, int h,
                   double elevation_deg, double azimuth_deg, double fov_y_deg) {
  Camera c;
  c.width_px = w;
  c.height_px = h;
  c.fov_y_deg = fov_y_deg;
  c.target_m = target;
  const double el = degToRad(elevation_deg), az = degToRad(azimuth_deg);
  c.eye_m = target + distance * Eigen::Vector3d(std::cos(el) * std::cos(az),
                                                std::cos(el) * std::sin(az), std::sin(el));
  return c;
}

namespace {

// The farthest point of a shape from the root origin, the shape at `X` (root <- shape).
double shapeReach(const Shape& s, const Eigen::Isometry3d& X) {
  std::vector<Eigen::Vector3d> corners;
  switch (s.type) {
    case ShapeType::Box:
      for (int k = 0; k < 8; ++k)
        corners.push_back(0.5 * Eigen::Vector3d((k & 1 ? 1 : -1) * s.box_size_m.x(),
                                                (k & 2 ? 1 : -1) * s.box_size_m.y(),
                                                (k & 4 ? 1 : -1) * s.box_size_m.z()));
      break;
    case ShapeType::Cylinder:  // its bounding box: the caps' squares
      for (int k = 0; k < 8; ++k)
        corners.push_back(Eigen::Vector3d((k & 1 ? 1 : -1) * s.radius_m,
                                          (k & 2 ? 1 : -1) * s.radius_m,
                                          (k & 4 ? 0.5 : -0.5) * s.length_m));
      break;
    case ShapeType::Sphere:
      return X.translation().norm() + s.radius_m;
    case ShapeType::Mesh:
      try {
        for (const Eigen::Vector3f& v : loadMesh(s.mesh_file).positions)
          corners.push_back(v.cast<double>().cwiseProduct(s.mesh_scale));
      } catch (const std::exception&) {  // drawn as nothing either: its origin
        corners.push_back(Eigen::Vector3d::Zero());
      }
      break;
  }
  double r = 0;
  for (const auto& c : corners) r = std::max(r, (X * c).norm());
  return r;
}

Eigen::Isometry3d isometryOf(const Pose& p) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = p.q.toRotationMatrix();
  X.translation() = p.p;
  return X;
}

}  // namespace

double robotBoundingRadius(const RobotDescription& robot) {
  double r = 0;
  for (const LinkDesc& l : robot.links) {
    const Eigen::Isometry3d X_RL = isometryOf(robot.linkPoseInRoot(l.name));
    for (const auto* shapes : {&l.visuals, &l.collisions})
      for (const Shape& s : *shapes) r = std::max(r, shapeReach(s, X_RL * isometryOf(s.origin)));
  }
  return r;
}

double framingDistance(double radius, double fov_y_deg, double aspect, double fill) {
  // The narrower half-angle; a sphere seen from d subtends asin(r/d).
  const double half_y = degToRad(0.5 * fov_y_deg);
  const double half = std::min(half_y, std::atan(std::tan(half_y) * aspect));
  return radius / std::sin(std::atan(fill * std::tan(half)));
}

Camera obliqueFraming(const std::vector<Eigen::Vector3d>& points, int w, int h,
                      double elevation_deg, double azimuth_deg, double fov_y_deg, double margin) {
  Eigen::Vector3d lo = points.front(), hi = lo;
  for (const auto& p : points) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  const Eigen::Vector3d mid = 0.5 * (lo + hi);
  // Every point inside the image's inner (1 - margin) part, in front of the near plane.
  const auto fits = [&](const Camera& c) {
    const Eigen::Matrix4d V = c.view(), PV = c.projection() * V;
    for (const auto& p : points) {
      if ((V * p.homogeneous()).z() > -c.near_m) return false;
      const Eigen::Vector4d clip = PV * p.homogeneous();
      if (std::abs(clip.x() / clip.w()) > 1 - margin || std::abs(clip.y() / clip.w()) > 1 - margin)
        return false;
    }
    return true;
  };
  // The sphere around the box fits from its framing distance: bisect between the box's radius
  // (too close) and that. 40 halvings: 1e-12 of the distance.
  const double r = std::max(0.5 * (hi - lo).norm(), 1e-3);
  double near = r * 1e-3,
         far = framingDistance(r, fov_y_deg, static_cast<double>(w) / h, 1 - margin);
  auto at = [&](double d) {
    return obliqueView(mid, d, w, h, elevation_deg, azimuth_deg, fov_y_deg);
  };
  for (int k = 0; k < 40; ++k) {
    const double d = 0.5 * (near + far);
    (fits(at(d)) ? far : near) = d;
  }
  Camera c = at(far);
  c.far_m = std::max(c.far_m, 2 * (far + r));
  return c;
}

}  // namespace amr
