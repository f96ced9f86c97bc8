#pragma once
// The lattice's elastic energy as pure functions of positions: the springs' (Eq. 7, 10, 11) or,
// for EnergyModel::kFem, the finite elements' (fem_energy.h), whichever the lattice was built with.
// Outside the energy's domain (coincident masses, an angle with cos² θ ≥ 1; for neo-Hookean
// elements a quadrature point with J ≤ 0) the energy is +∞.

#include "body/lattice.h"

namespace defvol {

/// Total energy [J].
///   lattice  springs and constants
///   X        #N by 3 positions
double energy(const Lattice& lattice, const Positions& X);

/// Energy and its gradient.
///   X        #N by 3 positions
///   G        #N by 3 output, ∂E/∂X (the negated spring forces on each mass)
/// Returns the energy; when it is +∞, G is left unspecified.
double energyAndGradient(const Lattice& lattice, const Positions& X, Positions& G);

/// Which second-derivative matrix to assemble. The two modified ones make every spring's Hessian
/// positive semidefinite before summing, so their sum is a descent model for Newton's method.
enum class HessianModel {
  kExact,
  /// Each spring's Hessian with its negative eigenvalues clamped to zero (the closest
  /// semidefinite matrix).
  kEigenClamped,
  /// Straight springs clamped as above (one scalar: their transverse stiffness under
  /// compression); angular springs as g''(c)∇c∇cᵀ, the Gauss–Newton part of
  /// g''∇c∇cᵀ + g'∇²c with the indefinite curvature of cos θ dropped. Semidefinite because
  /// g'' > 0 everywhere in the domain, and no eigensolver per spring (measured on the benchmark:
  /// the same Newton iteration counts as kEigenClamped, a fraction of the assembly time).
  kGaussNewton,
};
const char* toString(HessianModel model);

}  // namespace defvol
