#pragma once
// The finite-element energy's kernels (docs/model.md "Finite elements"): the integral of the
// hyperelastic density over the lattice's hull, by Gauss quadrature over the elements of a
// FemMesh. The finite-element model (fem_model.h) is made of these; the same contract as every
// energy term (energy_term.h).

#include <Eigen/Core>

#include "body/energy_term.h"
#include "body/fem_mesh.h"
#include "body/hyperelastic_law.h"
#include "body/material.h"

namespace defvol {

/// Σ_e Σ_q w_q Ψ(F_q) [J]; +∞ where the law is undefined at some point (neo-Hookean: J ≤ 0).
///   X  #N by 3 positions
double femEnergy(const FemMesh& mesh, FemLaw law, const Material& material, const Points& X);

/// The energy and G (#N by 3) = ∂E/∂X; G unspecified when the energy is +∞.
/// Adds ∂E/∂X into G (#N by 3).
double femAddEnergyAndGradient(const FemMesh& mesh, FemLaw law, const Material& material,
                               const Points& X, Points& G);

/// An element's Hessian over its n nodes in component blocks: ∂²E/∂x_(a,i)∂x_(b,k) (local nodes
/// a, b in FemMesh's order, axes i, k) at v[((3i + k)·n + b)·ld + a]. Laid out so that the
/// kernels' inner loops run over a contiguous a, padded to ld ≥ n.
struct FemElementMatrix {
  int n = 0;
  int ld = 0;
  std::vector<double> v;  ///< 9 n·ld entries

  double at(int a, int i, int b, int k) const { return v[((3 * i + k) * n + b) * ld + a]; }
};

/// Element e's Hessian. model kExact: the exact one; the semidefinite models (both the same
/// here): at every quadrature point the law's tangent with its indefinite part dropped in closed
/// form (neo-Hookean: the part of c·tr((F⁻¹dF)²) against c's sign; St. Venant–Kirchhoff: the
/// negative principal stresses), so the sum is positive semidefinite.
///   X  #N by 3 positions inside the energy's domain
void femElementHessian(const FemMesh& mesh, FemLaw law, const Material& material, int element,
                       const Points& X, HessianModel model, FemElementMatrix& K);

/// Signed Green–Lagrange strain at each mass: the principal strain of largest magnitude of
/// E = ½(FᵀF − I), F evaluated at the mass in each element holding it, the largest over those.
///   X  #N by 3 positions; returns #N values
Eigen::VectorXd femMassStrain(const FemMesh& mesh, const Points& X);

}  // namespace defvol
