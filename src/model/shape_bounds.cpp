#include "model/shape_bounds.h"

#include <algorithm>
#include <cmath>

namespace amr {

void growBounds(const Shape& c, const Pose& frame, Eigen::AlignedBox3d& box) {
  const Eigen::Quaterniond q = frame.q * c.origin.q;
  const Eigen::Vector3d o = frame.p + frame.q * c.origin.p;
  const Eigen::Matrix3d R = q.toRotationMatrix();
  if (c.type == ShapeType::Mesh) {
    for (const Eigen::Vector3d& p : c.hull_points_m) box.extend(o + R * p);
    return;
  }
  // Half extents along the frame's axes of the shape rotated by R: a box's Σ_j |R_ij|·h_j; a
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
  box.extend(o - e);
  box.extend(o + e);
}

Eigen::AlignedBox3d collisionBounds(const RobotDescription& robot) {
  Eigen::AlignedBox3d box;  // empty
  for (const LinkDesc& l : robot.links) {
    const Pose at = robot.linkPoseInRoot(l.name);
    for (const Shape& c : l.collisions) growBounds(c, at, box);
  }
  return box;
}

}  // namespace amr
