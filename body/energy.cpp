#include "body/energy.h"

#include "body/fem_energy.h"
#include "body/spring_terms.h"

namespace defvol {

using Eigen::Vector3d;

double energy(const Lattice& lattice, const Positions& X) {
  assert(X.rows() == lattice.massCount());
  if (lattice.fem())
    return femEnergy(lattice, X);
  double e = 0.0;
  for (const auto& s : lattice.straightSprings()) {
    const Vector3d d = X.row(s.q) - X.row(s.p);
    e += detail::straightTerm(d, s.rest, s.k, nullptr, nullptr, false);
  }
  const double zeta = lattice.zeta();
  const bool smooth = lattice.smoothExtraBending();
  for (const auto& s : lattice.angularSprings()) {
    const Vector3d u = X.row(s.a) - X.row(s.p);
    const Vector3d v = X.row(s.b) - X.row(s.p);
    e += detail::angularTerm(u, v, s.k, s.k_extra, zeta, smooth, nullptr, nullptr);
  }
  return e;
}

double energyAndGradient(const Lattice& lattice, const Positions& X, Positions& G) {
  assert(X.rows() == lattice.massCount());
  if (lattice.fem())
    return femEnergyAndGradient(lattice, X, G);
  G.setZero(X.rows(), 3);
  double e = 0.0;
  Vector3d g;
  for (const auto& s : lattice.straightSprings()) {
    const Vector3d d = X.row(s.q) - X.row(s.p);
    const double t = detail::straightTerm(d, s.rest, s.k, &g, nullptr, false);
    if (!std::isfinite(t))
      return detail::kInf;
    e += t;
    G.row(s.q) += g;
    G.row(s.p) -= g;
  }
  const double zeta = lattice.zeta();
  const bool smooth = lattice.smoothExtraBending();
  detail::Vector6d g6;
  for (const auto& s : lattice.angularSprings()) {
    const Vector3d u = X.row(s.a) - X.row(s.p);
    const Vector3d v = X.row(s.b) - X.row(s.p);
    const double t = detail::angularTerm(u, v, s.k, s.k_extra, zeta, smooth, &g6, nullptr);
    if (!std::isfinite(t))
      return detail::kInf;
    e += t;
    G.row(s.a) += g6.head<3>();
    G.row(s.b) += g6.tail<3>();
    G.row(s.p) -= g6.head<3>() + g6.tail<3>();
  }
  return e;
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
