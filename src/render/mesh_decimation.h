// A lighter copy of a triangle mesh for pictures where the robot is a few dozen pixels across
// (the videos): vertex clustering. The mesh's bounding box is cut into equal cubes, every vertex
// moves to the mean of the vertices in its cube, and the triangles whose three corners fall in
// fewer than three cubes vanish (as do repeats of one triangle). The cube is the smallest (found by
// bisection on the cubes along the box's longest side) that leaves at most the budget's triangles,
// so the copy keeps the mesh's outline to about a cube's size. Deterministic: the same mesh and
// budget give the same copy.
#pragma once

#include <cstddef>

#include "urdf/mesh_loader.h"

namespace amr {

// At most `budget` triangles (budget >= 1); the mesh itself when it has no more. Flat normals
// from each new triangle's corners, its winding kept.
TriangleMesh decimatedMesh(const TriangleMesh& mesh, std::size_t budget);

}  // namespace amr
