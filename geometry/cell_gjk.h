#pragma once
// The self-intersection test's narrow phase: GJK on two cells' 8-point convex hulls, as a boolean
// "distance <= tol".
//
// The simplex lives in the Minkowski difference A − B; v is the point of the current simplex
// closest to the origin, so |v| is an upper bound on the distance and, with w the support point of
// A − B in −v, v·w / |v| is a lower bound (no point of A − B lies beyond that plane). The loop
// stops as soon as one bound decides the question, which for clearly separated or clearly
// overlapping cells takes one or two iterations. The closest-point subroutines only ever return
// convex combinations of simplex points, so |v| stays a true upper bound even on degenerate
// simplices.
#include <Eigen/Core>
#include <array>

namespace defvol {

/// A lattice cell's 8 corner positions.
using CellHull = std::array<Eigen::Vector3d, 8>;

/// True when the hulls are within tol of each other. Undecided cases (iteration cap, no progress
/// from rounding) count as contact: a false contact only rejects a sample, a missed one lets an
/// interpenetrating shape through.
bool hullsWithin(const CellHull& a, const CellHull& b, double tol);

}  // namespace defvol
