#pragma once
// The lattice's elastic energy (Eq. 7, 10, 11) as pure functions of positions.
// Outside the energy's domain (coincident masses, an angle with cos² θ ≥ 1) the energy is +∞.

#include <Eigen/SparseCore>

#include "sim/lattice.h"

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

/// Sparse 3N by 3N Hessian ∂²E/∂X², DOF 3·mass + axis, both triangles stored.
/// With project_psd, each spring's Hessian is made positive semidefinite before it is summed
/// (the solver's choice); without it, the exact Hessian.
///   X  #N by 3 positions, inside the domain
Eigen::SparseMatrix<double> hessian(const Lattice& lattice, const Positions& X,
                                    bool project_psd = false);

}  // namespace defvol
