#pragma once
// The centre line of a lattice shape: the mean of each cross-section's masses, face A's first.
#include <Eigen/Core>

#include "body/lattice.h"

namespace defvol {

/// C #nx by 3: row i the mean of the masses (i, j, k) over j, k.
///   X  #N by 3, in any frame (C is in the same frame)
Eigen::MatrixX3d centreLine(const Lattice& lattice, const Positions& X);

}  // namespace defvol
