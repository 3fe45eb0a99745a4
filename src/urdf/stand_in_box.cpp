#include "urdf/stand_in_box.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "model/shape_bounds.h"

namespace amr {
namespace {

std::string sizeText(const Eigen::Vector3d& s) {  // to 3 digits: the picture's precision
  char b[96];
  std::snprintf(b, sizeof b, "%.3g x %.3g x %.3g m", s.x(), s.y(), s.z());
  return b;
}

}  // namespace

std::optional<StandInBox> standInBox(const LinkDesc& l) {
  StandInBox out;
  out.box.type = ShapeType::Box;
  if (!l.collisions.empty()) {
    Eigen::AlignedBox3d bounds;
    for (const Shape& c : l.collisions) growBounds(c, Pose{}, bounds);
    if (!bounds.isEmpty() && bounds.sizes().allFinite()) {
      out.box.box_size_m = bounds.sizes();
      out.box.origin.p = bounds.center();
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
