// The robot's visuals as indexed triangles in world coordinates, each vertex with its normal and
// colour: what the renderer hands OpenGL in one draw call for all the solid robots and one for
// all the ghosts. Built on the CPU because llvmpipe's cost is per draw call and per state change:
// a shape at a time through GL's matrix stack cost more than the robot's few hundred vertices.
#pragma once

#include <Eigen/Geometry>
#include <cstdint>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "render/scene.h"
#include "urdf/mesh_loader.h"

namespace amr {

struct TriangleBatch {
  std::vector<float> xyz, normal, rgba;  // 3, 3 and 4 a vertex
  // 3 a triangle: the closed shapes' (boxes, cylinders, spheres), wound counter-clockwise seen from
  // outside, so their far sides can be culled; and the meshes' as their files wind them (either
  // way: drawn from both sides).
  std::vector<std::uint32_t> index, mesh_index;
  void clear();
  std::size_t vertices() const { return xyz.size() / 3; }
};

// Mesh files read once, on first use, and each decimated copy made once (render/mesh_decimation.h).
class MeshCache {
 public:
  // The file's mesh; with a budget > 0 its copy of at most that many triangles.
  const TriangleMesh& get(const std::string& path, std::size_t triangle_budget = 0);

 private:
  std::map<std::pair<std::string, std::size_t>, TriangleMesh> meshes_;
};

// cos and sin of 2π·i/kCircleSegments, i = 0 … kCircleSegments (the last is the first again).
const std::vector<Eigen::Vector2d>& unitCircle();

// Appends every visual of `robot` at `pose`: in its visuals' colours, or a ghost's with every
// shape in `tint` (RGBA). Circles get `circle_segments` segments, a divisor of kCircleSegments;
// each mesh at most `mesh_triangles` triangles (0: as its file has them).
void appendRobot(TriangleBatch& batch, const RobotModel& robot, const RobotPose& pose,
                 MeshCache& meshes, const Eigen::Vector4d* tint = nullptr,
                 int circle_segments = kCircleSegments, std::size_t mesh_triangles = 0);

}  // namespace amr
