#include "render/floor_checker.h"

#include <Eigen/LU>
#include <algorithm>
#include <cmath>

namespace amr {
namespace {

// The camera is in the floor's plane when the floor-to-image homography's determinant is this
// small against its entries' scale: the floor is then a line, drawn as none.
constexpr double kDegenerateHomography = 1e-12;

}  // namespace

FloorSquare floorSquare(const Scene& scene) {
  Eigen::Vector2d c = Eigen::Vector2d::Zero();
  for (const auto& w : scene.waypoints_m) c += w / static_cast<double>(scene.waypoints_m.size());
  if (scene.floor_centre_m) c = *scene.floor_centre_m;
  const double tile = kFloorTile_m, n = std::ceil(scene.floor_extent_m / tile);
  const Eigen::Vector2d corner = (c / tile).array().floor() * tile;
  return {corner.array() - n * tile, corner.array() + n * tile};
}

FloorChecker::FloorChecker(const Eigen::Matrix4d& PV, int width_px, int height_px,
                           const FloorSquare& floor)
    : width_(width_px), lo_(floor.lo_m), hi_(floor.hi_m) {
  // A floor point (X, Y, 0, 1) to clip (x, y, w): H·(X, Y, 1); its normalised device depth z/w
  // is then linear in H⁻¹·(u, v, 1) = (X, Y, 1)/w, as X, Y and 1/w are.
  Eigen::Matrix3d H, D;
  const int rows[3] = {0, 1, 3}, cols[3] = {0, 1, 3};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) H(i, j) = PV(rows[i], cols[j]);
  const double det = H.determinant(), scale = H.cwiseAbs().maxCoeff();
  sees_floor_ = std::abs(det) > kDegenerateHomography * scale * scale * scale;
  Eigen::Matrix<double, 4, 3> M = Eigen::Matrix<double, 4, 3>::Zero();
  if (sees_floor_) {
    const Eigen::Matrix3d Hi = H.inverse();
    M.topRows<3>() = Hi;
    M.row(3) = Eigen::RowVector3d(PV(2, 0), PV(2, 1), PV(2, 3)) * Hi;
  }
  // A pixel's centre in normalised device coordinates: u = 2(x + 0.5)/W - 1, v likewise.
  a_ = M.col(0) * (2.0 / width_px);
  b0_ = M.col(0) * (1.0 / width_px - 1) + M.col(1) * (1.0 / height_px - 1) + M.col(2);
  by_ = M.col(1) * (2.0 / height_px);
  squares_ = static_cast<int>(std::lround((hi_.x() - lo_.x()) / kFloorTile_m));
  const Eigen::Vector2d k = (lo_ / kFloorTile_m).array().round();
  parity_ = static_cast<int>(std::fmod(std::abs(k.x() + k.y()), 2.0));
}

namespace {

// The columns x (whole pixels, [lo, hi)) where a·x + b ≥ 0, narrowing [lo, hi).
void keep(double a, double b, int& lo, int& hi) {
  if (a == 0) {
    if (b < 0) hi = lo;
    return;
  }
  const double root = std::clamp(-b / a, -1.0, static_cast<double>(hi) + 1);
  if (a > 0)
    lo = std::max(lo, static_cast<int>(std::ceil(root)));
  else
    hi = std::min(hi, static_cast<int>(std::floor(root)) + 1);
}

void fill(std::uint8_t* rgb, int from, int to, const std::uint8_t* c) {
  const std::uint8_t r = c[0], g = c[1], b = c[2];  // not a 3-byte memmove call a pixel
  for (std::uint8_t* p = rgb + 3 * from; p < rgb + 3 * to; p += 3) {
    p[0] = r;
    p[1] = g;
    p[2] = b;
  }
}

}  // namespace

void FloorChecker::row(int y, std::uint8_t* rgb) const {
  int lo = 0, hi = sees_floor_ ? width_ : 0;
  const Eigen::Vector4d a = a_, b = b0_ + by_ * y;
  // Inside: in front of the camera, within the depth range and the square (X = q0/q2, q2 > 0).
  keep(a[2], b[2], lo, hi);
  keep(a[3], b[3] + 1, lo, hi);
  keep(-a[3], 1 - b[3], lo, hi);
  keep(a[0] - lo_.x() * a[2], b[0] - lo_.x() * b[2], lo, hi);
  keep(hi_.x() * a[2] - a[0], hi_.x() * b[2] - b[0], lo, hi);
  keep(a[1] - lo_.y() * a[2], b[1] - lo_.y() * b[2], lo, hi);
  keep(hi_.y() * a[2] - a[1], hi_.y() * b[2] - b[1], lo, hi);
  lo = std::min(lo, width_);
  hi = std::max(hi, lo);
  fill(rgb, 0, lo, kBackgroundRgb);
  fill(rgb, hi, width_, kBackgroundRgb);
  if (lo >= hi) return;
  // Along each axis the floor point moves one way along the row (d(q_axis/q2)/dx has the sign of
  // a_axis·b2 − a2·b_axis at every x): from the square at the row's first floor pixel, each edge
  // crossed is the next square's, at the column where q_axis − edge·q2 = 0.
  struct Axis {
    int square, step, ends;
  };
  const auto edgeColumn = [&](int axis, const Axis& s) {
    const double e = lo_[axis] + (s.square + (s.step > 0)) * kFloorTile_m,
                 slope = a[axis] - e * a[2];
    const double cross = slope != 0 ? -(b[axis] - e * b[2]) / slope : hi;
    return static_cast<int>(std::ceil(std::clamp(cross, -1.0, static_cast<double>(hi))));
  };
  const auto start = [&](int axis) {
    const double at = (a[axis] * lo + b[axis]) / (a[2] * lo + b[2]);
    Axis s{
        std::clamp(static_cast<int>(std::floor((at - lo_[axis]) / kFloorTile_m)), 0, squares_ - 1),
        a[axis] * b[2] - a[2] * b[axis] >= 0 ? 1 : -1, 0};
    s.ends = std::max(lo + 1, edgeColumn(axis, s));
    return s;
  };
  Axis along[2] = {start(0), start(1)};
  for (int x = lo; x < hi;) {
    const int to = std::min({hi, along[0].ends, along[1].ends});
    fill(rgb, x, to,
         ((along[0].square + along[1].square + parity_) & 1) ? kFloorDarkRgb : kFloorLightRgb);
    x = to;
    for (int axis : {0, 1}) {
      Axis& s = along[axis];
      if (x != s.ends) continue;
      s.square = std::clamp(s.square + s.step, 0, squares_ - 1);
      s.ends = std::max(x + 1, edgeColumn(axis, s));
    }
  }
}

}  // namespace amr
