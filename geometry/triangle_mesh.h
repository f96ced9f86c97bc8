#pragma once
// A triangle mesh as plain data (libigl style).

#include <Eigen/Core>

namespace defvol {

struct TriangleMesh {
  Eigen::MatrixX3d V;  ///< #V by 3 vertex positions [m]
  Eigen::MatrixX3i F;  ///< #F by 3 vertex indices, counter-clockwise seen from outside
};

/// True when every edge is shared by exactly two triangles (a closed surface): only then does
/// "inside the mesh" mean something.
bool isClosed(const TriangleMesh& mesh);

/// Faces whose area is zero to round-off (collinear corners): they have no surface, and `check`
/// counts them, since a mesh exporter that leaves them may leave other damage.
int zeroAreaFaces(const TriangleMesh& mesh);

}  // namespace defvol
