#pragma once
// The deformed lattice as a drawable surface: the outer faces of its boundary cells, each of the
// six sides of the lattice (x−, x+, y−, y+, z−, z+) a grid of quads split into triangles. Vertices
// are duplicated per side, so normals are smooth along a side (the lattice bends smoothly) and
// sharp across the edges between sides (its cross-section is a rectangle).
#include <Eigen/Core>
#include <vector>

#include "sim/lattice.h"

namespace defvol::render {

/// Topology, built once per lattice.
struct LatticeSurface {
  std::vector<int> mass;  ///< #V: the mass each surface vertex sits on
  Eigen::MatrixX2f grid;  ///< #V by 2 lattice coordinates within the vertex's side
  Eigen::MatrixX3i F;     ///< #F by 3 vertex indices, counter-clockwise seen from outside
};

LatticeSurface latticeSurface(const Lattice& lattice);

/// Vertex positions and area-weighted smooth normals within each side.
///   X  #N by 3 mass positions
///   V  #V by 3 surface vertex positions (output)
///   N  #V by 3 unit normals, outward (output)
void surfaceGeometry(const LatticeSurface& surface, const Positions& X, Eigen::MatrixX3f& V,
                     Eigen::MatrixX3f& N);

}  // namespace defvol::render
