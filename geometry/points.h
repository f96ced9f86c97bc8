#pragma once
// The plain data every geometric query takes: points, and the convex cells they span. The body's
// shapes (body/lattice.h Positions) are Points, so the geometry needs no body to work on one.
#include <Eigen/Core>

namespace defvol {

/// #P by 3 points, one row per point. Row-major, so that a flat 3P vector (x0 y0 z0 x1 ...) is a
/// view of the same memory.
using Points = Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor>;

/// #C by 8 indices into a point set: the corners of each convex cell (a hexahedron; the corner
/// order is the one that made the cells, e.g. Lattice::cells()).
using CellCorners = Eigen::Matrix<int, Eigen::Dynamic, 8, Eigen::RowMajor>;

}  // namespace defvol
