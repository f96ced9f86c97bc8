#include "body/energy.h"

#include <cassert>
#include <cmath>
#include <limits>

namespace defvol {

double energy(const Lattice& lattice, const Positions& X) {
  assert(X.rows() == lattice.massCount());
  const auto& terms = lattice.energyTerms();
  double e = terms.front()->energy(X);
  for (size_t t = 1; t < terms.size(); ++t)
    e += terms[t]->energy(X);
  return e;
}

double energyAndGradient(const Lattice& lattice, const Positions& X, Positions& G) {
  assert(X.rows() == lattice.massCount());
  G.setZero(X.rows(), 3);
  const auto& terms = lattice.energyTerms();
  double e = terms.front()->addEnergyAndGradient(X, G);
  for (size_t t = 1; t < terms.size() && std::isfinite(e); ++t)
    e += terms[t]->addEnergyAndGradient(X, G);
  return std::isfinite(e) ? e : std::numeric_limits<double>::infinity();
}

const char* toString(HessianModel model) {
  switch (model) {
    case HessianModel::kExact:
      return "exact";
    case HessianModel::kEigenClamped:
      return "eigen-clamped";
    case HessianModel::kGaussNewton:
      return "gauss-newton";
  }
  return "unknown";
}

}  // namespace defvol
