#pragma once
// The collision tests' lattice: 2×2×2 masses, one cell of 0.1 m; at rest it spans x ∈ [0, 0.1],
// y, z ∈ [−0.05, 0.05].
#include "body/lattice.h"

namespace defvol {

inline Lattice unitCellLattice() {
  LatticeSettings s;
  s.dims = {2, 2, 2};
  s.spacing = {0.1, 0.1, 0.1};
  s.material = materialFromYoungPoisson(1e6, 0.3).value();
  return Lattice::create(s).value();
}

}  // namespace defvol
