#include "render/camera.h"

#include <algorithm>
#include <cmath>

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
    const double f = 1.0 / std::tan(0.5 * fov_y_deg * M_PI / 180.0);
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
  const double el = elevation_deg * M_PI / 180.0, az = azimuth_deg * M_PI / 180.0;
  c.eye_m = target + distance * Eigen::Vector3d(std::cos(el) * std::cos(az),
                                                std::cos(el) * std::sin(az), std::sin(el));
  return c;
}

}  // namespace amr
