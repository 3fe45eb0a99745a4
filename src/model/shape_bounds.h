// Axis-aligned bounds of collision geometry: one shape's in its link frame, and the whole robot's
// in its root frame (the footprint a fleet manager plans with). Boxes, cylinders and spheres are
// bounded exactly, meshes by their hull points.
#pragma once

#include <Eigen/Geometry>

#include "model/robot_description.h"

namespace amr {

// Grows `box` to hold shape c placed by its origin in a frame that is `frame` in the box's frame.
void growBounds(const Shape& c, const Pose& frame, Eigen::AlignedBox3d& box);
// Every link's collisions in the root frame [m]; empty when the robot has none.
Eigen::AlignedBox3d collisionBounds(const RobotDescription& robot);

}  // namespace amr
