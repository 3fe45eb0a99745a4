#include "urdf/stand_in_box.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <cstdio>

namespace amr {
namespace {

std::string sizeText(const Eigen::Vector3d& s) {  // to 3 digits: the picture's precision
  char b[96];
  std::snprintf(b, sizeof b, "%.3g x %.3g x %.3g m", s.x(), s.y(), s.z());
  return b;
}

// The link-frame bounding box [lo, hi] of one collision shape, grown to hold it.
void addBounds(const Shape& c, Eigen::Vector3d& lo, Eigen::Vector3d& hi) {
  const Eigen::Matrix3d R = c.origin.q.toRotationMatrix();
  if (c.type == ShapeType::Mesh) {
    for (const Eigen::Vector3d& p : c.hull_points_m) {
      const Eigen::Vector3d x = c.origin.p + R * p;
      lo = lo.cwiseMin(x);
      hi = hi.cwiseMax(x);
    }
    return;
  }
  // Half extents along the link axes of the shape rotated by R: a box's Σ_j |R_ij|·h_j; a
  // cylinder's (axis R·z, half length h, radius r) |R_i2|·h + r·√(1 − R_i2²); a sphere's r.
  Eigen::Vector3d e;
  switch (c.type) {
    case ShapeType::Box:
      e = R.cwiseAbs() * (0.5 * c.box_size_m);
      break;
    case ShapeType::Cylinder:
      for (int i = 0; i < 3; ++i)
        e[i] = std::abs(R(i, 2)) * 0.5 * c.length_m +
               c.radius_m * std::sqrt(std::max(0.0, 1 - R(i, 2) * R(i, 2)));
      break;
    default:  // Sphere
      e = Eigen::Vector3d::Constant(c.radius_m);
  }
  lo = lo.cwiseMin(c.origin.p - e);
  hi = hi.cwiseMax(c.origin.p + e);
}

}  // namespace

std::optional<StandInBox> standInBox(const LinkDesc& l) {
  StandInBox out;
  out.box.type = ShapeType::Box;
  if (!l.collisions.empty()) {
    Eigen::Vector3d lo = Eigen::Vector3d::Constant(INFINITY), hi = -lo;
    for (const Shape& c : l.collisions) addBounds(c, lo, hi);
    if ((hi - lo).allFinite()) {
      out.box.box_size_m = hi - lo;
      out.box.origin.p = 0.5 * (lo + hi);
      out.what = "the bounding box of its collision geometry, " + sizeText(out.box.box_size_m);
      return out;
    }
  }
  if (l.mass_kg <= 0) return std::nullopt;
  // The solid box of mass m with the principal moments I1, I2, I3 (I1 = m·(y² + z²)/12, ...):
  // x² = 6·(I2 + I3 − I1)/m, and so on; a side the triangle inequality leaves negative is 0.
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(l.inertia_kgm2);
  const Eigen::Vector3d I = eig.eigenvalues();
  Eigen::Matrix3d V = eig.eigenvectors();
  for (int i = 0; i < 3; ++i) {  // each axis pointing its largest component positive, right-handed
    Eigen::Index at;
    V.col(i).cwiseAbs().maxCoeff(&at);
    if (V(at, i) < 0) V.col(i) = -V.col(i);
  }
  if (V.determinant() < 0) V.col(2) = -V.col(2);
  for (int i = 0; i < 3; ++i)
    out.box.box_size_m[i] =
        std::sqrt(std::max(0.0, 6 * (I[(i + 1) % 3] + I[(i + 2) % 3] - I[i]) / l.mass_kg));
  out.box.origin.p = l.inertial_origin.p;
  out.box.origin.q = l.inertial_origin.q * Eigen::Quaterniond(V);
  out.what = "the solid box of its mass and principal moments of inertia (no collision), " +
             sizeText(out.box.box_size_m);
  return out;
}

}  // namespace amr
