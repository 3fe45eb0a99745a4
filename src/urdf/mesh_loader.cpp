#include "urdf/mesh_loader.h"

#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <Eigen/Geometry>
#include <assimp/Importer.hpp>

namespace amr {

TriangleMesh loadMesh(const std::string& path) {
  Assimp::Importer importer;
  const aiScene* scene =
      importer.ReadFile(path, aiProcess_Triangulate | aiProcess_PreTransformVertices);
  if (!scene) throw MeshError("cannot read mesh '" + path + "': " + importer.GetErrorString());
  TriangleMesh out;
  for (unsigned m = 0; m < scene->mNumMeshes; ++m) {
    const aiMesh* mesh = scene->mMeshes[m];
    for (unsigned f = 0; f < mesh->mNumFaces; ++f) {
      const aiFace& face = mesh->mFaces[f];
      if (face.mNumIndices != 3) continue;  // points and lines
      Eigen::Vector3f p[3];
      for (unsigned k = 0; k < 3; ++k) {
        const aiVector3D& q = mesh->mVertices[face.mIndices[k]];
        p[k] = {q.x, q.y, q.z};
      }
      // Flat normals from the triangle itself: files often carry none, or zeros (STL facets).
      Eigen::Vector3f n = (p[1] - p[0]).cross(p[2] - p[0]);
      if (n.squaredNorm() == 0.0f) continue;  // degenerate
      n.normalize();
      for (const auto& q : p) {
        out.positions.push_back(q);
        out.normals.push_back(n);
      }
    }
  }
  if (out.positions.empty()) throw MeshError("mesh '" + path + "' holds no triangles");
  return out;
}

}  // namespace amr
