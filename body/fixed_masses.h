#pragma once
// The generic manipulation constraint (paper §2.3): some masses held at target positions.
// Every other constraint kind (the pipe's five parameters, a poked plate) produces one of these.

#include <vector>

#include "body/lattice.h"
#include "core/result.h"

namespace defvol {

struct FixedMasses {
  std::vector<int> indices;  ///< #F distinct mass indices
  Positions targets;         ///< #F by 3 prescribed positions, row r for indices[r]

  /// Checks indices (in range, distinct, at least one) and targets (finite, one per index).
  Status validate(const Lattice& lattice) const;
  /// #N flags, true where a mass is fixed.
  std::vector<bool> mask(int mass_count) const;
  /// Writes the targets into X (#N by 3).
  void apply(Positions& X) const;
};

}  // namespace defvol
