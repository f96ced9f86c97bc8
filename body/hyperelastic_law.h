#pragma once
// Hyperelastic energy densities Ψ(F) of the finite-element model (docs/model.md "Finite
// elements") and their first Piola–Kirchhoff stress P = ∂Ψ/∂F, pure functions of the deformation
// gradient F at one quadrature point (F_ij: i the spatial axis, j the rest axis). Each law's
// second derivative is assembled in closed form by the element (fem_energy.cpp).

#include <Eigen/Core>
#include <string>

#include "body/material.h"
#include "core/result.h"

namespace defvol {

enum class FemLaw {
  /// Ψ = μ/2 (tr FᵀF − 3) − μ ln J + λ/2 (ln J)², J = det F; +∞ for J ≤ 0. Its barrier at J → 0
  /// keeps every quadrature point's volume positive: a line search that starts inside never
  /// leaves, so no element inverts.
  kNeoHookean,
  /// Ψ = μ E:E + λ/2 (tr E)², E = ½(FᵀF − I): linear elasticity in the Green–Lagrange strain,
  /// CalculiX's *ELASTIC under NLGEOM. Defined for every F (it does not resist inversion: under
  /// strong compression its energy falls again past J ≈ 0.58 uniaxially).
  kStVenantKirchhoff,
};
const char* toString(FemLaw law);
/// "neo-hookean" or "stvk".
Result<FemLaw> femLawFromString(const std::string& name);

/// Ψ(F) [J/m³]; P (3×3) when asked. +∞ outside the law's domain (P then unspecified).
double energyDensity(FemLaw law, const Material& material, const Eigen::Matrix3d& F,
                     Eigen::Matrix3d* P = nullptr);

}  // namespace defvol
