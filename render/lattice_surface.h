#pragma once
// The deformed lattice as a drawable surface: the outer faces of its boundary cells, each of the
// six sides of the lattice (x−, x+, y−, y+, z−, z+) a grid of quads split into triangles. Vertices
// are duplicated per side, so normals are smooth along a side (the lattice bends smoothly) and
// sharp across the edges between sides (its cross-section is a rectangle).
#include <Eigen/Core>
#include <array>
#include <vector>

#include "geometry/points.h"

namespace defvol::render {

/// The body as the renderer sees it: a grid of points, dims[0] × dims[1] × dims[2], point
/// (i, j, k) at row (i dims[1] + j) dims[2] + k of rest (a Lattice's masses in index order).
struct BodyGrid {
  std::array<int, 3> dims{2, 2, 2};  ///< each ≥ 2
  Points rest;                       ///< #N by 3 rest positions: which side faces out
};

/// Topology, built once per body.
struct LatticeSurface {
  std::vector<int> mass;  ///< #V: the mass each surface vertex sits on
  Eigen::MatrixX2f grid;  ///< #V by 2 lattice coordinates within the vertex's side
  Eigen::MatrixX3i F;     ///< #F by 3 vertex indices, counter-clockwise seen from outside
};

LatticeSurface latticeSurface(const BodyGrid& grid);

/// Vertex positions and area-weighted smooth normals within each side.
///   X  #N by 3 mass positions
///   V  #V by 3 surface vertex positions (output)
///   N  #V by 3 unit normals, outward (output)
void surfaceGeometry(const LatticeSurface& surface, const Points& X, Eigen::MatrixX3f& V,
                     Eigen::MatrixX3f& N);

}  // namespace defvol::render
