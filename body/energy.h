#pragma once
// The body's energy as pure functions of positions: the sum of the lattice's energy terms
// (Lattice::energyTerms(): its elastic model, the springs' Eq. 7, 10, 11 or the finite elements').
// Outside the energy's domain (coincident masses, an angle with cos² θ ≥ 1; for neo-Hookean
// elements a quadrature point with J ≤ 0) the energy is +∞. The Hessian is assembled by the
// solvers (solve/reduced_hessian.h).

#include "body/energy_term.h"
#include "body/lattice.h"

namespace defvol {

/// Total energy [J].
///   X        #N by 3 positions
double energy(const Lattice& lattice, const Positions& X);

/// Energy and its gradient.
///   X        #N by 3 positions
///   G        #N by 3 output, ∂E/∂X (the negated forces on each mass)
/// Returns the energy; when it is +∞, G is left unspecified.
double energyAndGradient(const Lattice& lattice, const Positions& X, Positions& G);

}  // namespace defvol
