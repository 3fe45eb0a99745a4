// Triangle meshes for URDF visuals, read with Assimp (STL, OBJ, DAE, ...). Used by the renderer
// only: the physics backend takes primitive collision shapes.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

namespace amr {

struct TriangleMesh {
  std::vector<Eigen::Vector3f> positions;  // three per triangle [m, in the mesh's own units]
  std::vector<Eigen::Vector3f> normals;    // one per position: the triangle's (flat shading)
};

// Throws RenderError naming the file if Assimp cannot read it or it holds no triangles.
TriangleMesh loadMesh(const std::string& path);

}  // namespace amr
