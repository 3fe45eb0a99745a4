// loadMesh in a build without Assimp (-DAMRTWIN_PICTURES=OFF): every mesh file is refused, so a
// URDF with a mesh collision is refused at its line (urdf_loader.cpp) instead of loaded without it.
#include "urdf/mesh_loader.h"

namespace amr {

TriangleMesh loadMesh(const std::string& path) {
  throw MeshError("cannot read mesh '" + path +
                  "': mesh files need Assimp, which this amrtwin leaves out (configured with "
                  "-DAMRTWIN_PICTURES=OFF); give the collision as a box, cylinder or sphere");
}

}  // namespace amr
