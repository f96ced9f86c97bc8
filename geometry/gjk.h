#pragma once
// GJK on small convex point sets: a lattice cell's 8 corners, a mesh triangle's 3, a point. The
// self-intersection test asks whether two cells are within a tolerance (hullsWithin); the
// collision world asks how far a cell is from a triangle (hullDistance).
//
// The simplex lives in the Minkowski difference A − B; v is the point of the current simplex
// closest to the origin, so |v| is an upper bound on the distance and, with w the support point of
// A − B in −v, v·w / |v| is a lower bound (no point of A − B lies beyond that plane). The
// closest-point subroutines only ever return convex combinations of simplex points, so |v| stays
// a true upper bound even on degenerate simplices.
#include <Eigen/Core>
#include <array>

namespace defvol {

/// A lattice cell's 8 corner positions.
using CellHull = std::array<Eigen::Vector3d, 8>;

/// The convex hull of n ≥ 1 points (not owned).
struct PointSet {
  const Eigen::Vector3d* points;
  int n;
};

/// True when the hulls are within tol of each other. The loop stops as soon as one bound
/// decides, which for clearly separated or clearly overlapping cells takes one or two
/// iterations. Undecided cases (iteration cap, no progress from rounding) count as contact: a
/// false contact only rejects a sample, a missed one lets an interpenetrating shape through.
bool hullsWithin(const CellHull& a, const CellHull& b, double tol);

/// The distance between the hulls of a and b [m], to within a relative 1e-10 (an upper bound);
/// 0 with *overlap set when they touch or overlap. A pure function of the points: the same
/// points in the same order give the same bits.
double hullDistance(PointSet a, PointSet b, bool* overlap);

}  // namespace defvol
