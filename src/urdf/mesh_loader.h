// Triangle meshes of URDF visuals and collisions, read with Assimp (STL, OBJ, DAE, ...): the
// renderer draws the visuals, the URDF loader takes the convex hull of a collision mesh.
#pragma once

#include <Eigen/Core>
#include <stdexcept>
#include <string>
#include <vector>

namespace amr {

struct TriangleMesh {
  std::vector<Eigen::Vector3f> positions;  // three per triangle [m, in the mesh's own units]
  std::vector<Eigen::Vector3f> normals;    // one per position: the triangle's (flat shading)
};

// A mesh file that cannot be used; the message names the file.
struct MeshError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Throws MeshError naming the file if Assimp cannot read it or it holds no triangles.
TriangleMesh loadMesh(const std::string& path);

}  // namespace amr
