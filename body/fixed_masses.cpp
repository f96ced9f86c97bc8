#include "body/fixed_masses.h"

#include <string>

namespace defvol {

Status FixedMasses::validate(const Lattice& lattice) const {
  if (indices.empty()) {
    return Error{"a constraint must fix at least one mass, or the lattice floats freely"};
  }
  if (targets.rows() != static_cast<int>(indices.size())) {
    return Error{"a constraint has " + std::to_string(indices.size()) + " fixed masses but " +
                 std::to_string(targets.rows()) + " target positions"};
  }
  std::vector<bool> seen(lattice.massCount(), false);
  for (size_t r = 0; r < indices.size(); ++r) {
    const int m = indices[r];
    if (m < 0 || m >= lattice.massCount()) {
      return Error{"fixed mass index " + std::to_string(m) + " is outside the lattice (0.." +
                   std::to_string(lattice.massCount() - 1) + ")"};
    }
    if (seen[m])
      return Error{"mass " + std::to_string(m) + " is fixed twice"};
    seen[m] = true;
    if (!targets.row(r).allFinite()) {
      return Error{"the target of fixed mass " + std::to_string(m) + " is not finite"};
    }
  }
  return Ok{};
}

std::vector<bool> FixedMasses::mask(int mass_count) const {
  std::vector<bool> out(mass_count, false);
  for (int m : indices)
    out[m] = true;
  return out;
}

void FixedMasses::apply(Positions& X) const {
  for (size_t r = 0; r < indices.size(); ++r)
    X.row(indices[r]) = targets.row(r);
}

}  // namespace defvol
