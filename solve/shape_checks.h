#pragma once
// Validity of a shape (docs/model.md "A valid shape", paper §3 "Elasticity limit"): elastic
// limits, inverted cells, self-intersection. Stability lives in stability.h.

#include <utility>
#include <vector>

#include "body/lattice.h"
#include "core/result.h"

namespace defvol {

/// The material's elastic limits.
struct ShapeLimits {
  /// max |l − l0| / l0 over straight springs, or for finite elements the largest principal
  /// Green–Lagrange strain at a mass (dimensionless; the two agree to first order)
  double strain = 0.1;
  double curvature = 10.0;  ///< max |cos θ| / (l_a + l_b) over angular springs [1/m]

  /// Both finite and positive.
  Status validate() const;
};

/// Cells are the boxes between 8 lattice points; cell (i, j, k), i < nx−1, j < ny−1, k < nz−1,
/// has index (i*(ny−1) + j)*(nz−1) + k and its base corner at mass (i, j, k).
int cellCount(const Lattice& lattice);

/// The elastic model's largest |strain| (ElasticModel::maxStrain): max |l − l0| / l0 over
/// straight springs, or the largest |principal Green–Lagrange strain| at a mass.
///   X  #N by 3 positions
double maxStrain(const Lattice& lattice, const Positions& X);

/// Signed local strain at each mass in the elastic model's measure (ElasticModel::massStrain;
/// negative: compressed, positive: stretched). The largest |value| over all masses equals
/// maxStrain. The renderer's strain colours.
///   X  #N by 3 positions
///   returns #N values
Eigen::VectorXd massStrain(const Lattice& lattice, const Positions& X);

/// max |cos θ| / (l_a + l_b) over angular springs [1/m] (the paper's curvature estimate).
double maxCurvature(const Lattice& lattice, const Positions& X);

/// Cells having a corner whose three edges into the cell (ordered as the rest axes x, y, z are at
/// that corner) span a non-positive signed volume: the cell is flipped or flattened there.
/// All 8 corners are checked, not only the base corner, so a fold at any corner is caught.
std::vector<int> invertedCells(const Lattice& lattice, const Positions& X);

/// Pairs (c1 < c2) of cells that share no lattice point and whose convex hulls touch or overlap.
/// Adjacent cells (sharing a corner, edge or face) touch by construction and are not reported.
///   max_pairs  stop after this many pairs (0: report all)
std::vector<std::pair<int, int>> selfIntersections(const Lattice& lattice, const Positions& X,
                                                   int max_pairs = 0);

struct ShapeReport {
  double strain_max = 0.0;
  double curvature_max = 0.0;
  int inverted_cells = 0;
  bool self_intersecting = false;

  bool withinLimits(const ShapeLimits& limits) const {
    return strain_max <= limits.strain && curvature_max <= limits.curvature;
  }
  /// Within limits, no inverted cell and no self-intersection (stability is checked apart).
  bool valid(const ShapeLimits& limits) const {
    return withinLimits(limits) && inverted_cells == 0 && !self_intersecting;
  }
};

ShapeReport checkShape(const Lattice& lattice, const Positions& X);

}  // namespace defvol
