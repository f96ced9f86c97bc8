#pragma once
// Mesh files (OBJ, STL, PLY, COLLADA, glTF, …) through assimp. The only file that includes
// assimp.

#include <cstdint>
#include <string>

#include "core/result.h"
#include "geometry/mesh_frame.h"
#include "geometry/triangle_mesh.h"

namespace defvol {

/// The default cap on a mesh file's size: a million triangles (the scenario's default cap) take
/// well under this in any format assimp reads.
constexpr std::uintmax_t kDefaultMaxMeshBytes = std::uintmax_t{256} << 20;

struct ImportedMesh {
  TriangleMesh mesh;  ///< in defvol's frame: +Z up, metres (see loadMesh)
  MeshFrame frame;    ///< the frame the file was read in, and what was done to it
};

/// Every mesh in the file, node transforms applied, triangulated, identical vertices joined, in
/// defvol's frame (+Z up, metres):
///   - COLLADA: as the file states it. A Z_UP file is taken as is; a Y_UP file (or one without
///     <up_axis>) is turned by +90° about x, so that +Y becomes +Z; an X_UP file is turned so
///     that +X becomes +Z (and the spec's right axis, -Y, becomes +X). <unit meter="s"> scales
///     the coordinates by s.
///   - glTF (.gltf, .glb): +Y up and metres by its spec: turned by +90° about x, like Y_UP.
///   - OBJ, STL, PLY and the rest state no frame: taken as is.
/// Errors: the file is missing or over max_bytes, assimp cannot read it, it holds no triangles, a
/// vertex is not finite, a face names a vertex the mesh lacks, or a COLLADA header states an
/// unknown up axis or unit. Faces of zero area are kept (OMPL.app's cubicles has 16, its
/// Twistycool 2): they have no surface to collide with, and dropping one may open a closed mesh.
Result<ImportedMesh> loadMesh(const std::string& path,
                              std::uintmax_t max_bytes = kDefaultMaxMeshBytes);

}  // namespace defvol
