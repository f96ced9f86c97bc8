#pragma once
// The finite-element energy of a lattice (docs/model.md "Finite elements"): the integral of the
// hyperelastic density over the hull, by Gauss quadrature over the elements of Lattice::fem().
// The same contract as energy.h's spring functions, which call these for EnergyModel::kFem.

#include <Eigen/Core>

#include "sim/energy.h"
#include "sim/lattice.h"

namespace defvol {

/// Σ_e Σ_q w_q Ψ(F_q) [J]; +∞ where the law is undefined at some point (neo-Hookean: J ≤ 0).
///   X  #N by 3 positions
double femEnergy(const Lattice& lattice, const Positions& X);

/// The energy and G (#N by 3) = ∂E/∂X; G unspecified when the energy is +∞.
double femEnergyAndGradient(const Lattice& lattice, const Positions& X, Positions& G);

/// Element e's Hessian, 3n by 3n for its n nodes, DOF 3·local node + axis (FemMesh's order).
/// model kExact: the exact one; the semidefinite models: every quadrature point's tangent
/// projected (projectedTangent), so the sum is positive semidefinite.
///   X  #N by 3 positions inside the energy's domain
void femElementHessian(const Lattice& lattice, int element, const Positions& X, HessianModel model,
                       Eigen::MatrixXd& K);

/// Signed Green–Lagrange strain at each mass: the principal strain of largest magnitude of
/// E = ½(FᵀF − I), F evaluated at the mass in each element holding it, the largest over those.
///   X  #N by 3 positions; returns #N values
Eigen::VectorXd femMassStrain(const Lattice& lattice, const Positions& X);

}  // namespace defvol
