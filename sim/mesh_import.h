#pragma once
// Mesh files (OBJ, STL, PLY, glTF, …) through assimp. The only file that includes assimp.

#include <string>

#include "sim/result.h"
#include "sim/triangle_mesh.h"

namespace defvol {

/// Every mesh in the file, node transforms applied, triangulated, identical vertices joined.
/// Errors: the file is missing, assimp cannot read it, or it holds no triangles.
Result<TriangleMesh> loadMesh(const std::string& path);

}  // namespace defvol
