#pragma once
// Stability of an equilibrium: is the exact Hessian on the free masses positive definite?
// The sign is read off the inertia of a sparse LDLᵀ (Sylvester's law); the smallest eigenvalue,
// when asked for, by shift-invert Lanczos (Spectra) on the same factorization; for an unstable H,
// the most negative eigenpair by Lanczos, whose vector the solvers follow off the saddle.

#include <Eigen/Core>
#include <Eigen/SparseCore>

namespace defvol {

struct StabilityReport {
  bool stable = false;        ///< all pivots of LDLᵀ positive
  int negative_pivots = 0;    ///< non-positive pivots (the count of negative eigenvalues in exact
                              ///< arithmetic; only the sign is reliable for an indefinite H)
  double min_eigenvalue = 0;  ///< NaN unless computed or unstable [N/m]
  Eigen::VectorXd direction;  ///< unit eigenvector of λ_min when unstable (else empty)
  double curvature = 0;       ///< dᵀHd of that direction, λ_min
};

/// H  n by n symmetric reduced Hessian (both triangles stored)
/// compute_min_eigenvalue  also find λ_min (costs a few dozen solves)
StabilityReport analyzeStability(const Eigen::SparseMatrix<double>& H, bool compute_min_eigenvalue);

/// The buckling mode of an unstable H: the eigenvector of the most negative λ in H v = λ K v,
/// K the positive definite stiffness at rest (classical linear buckling analysis). Measured in K's
/// metric, short-wavelength folds of single cells are expensive and the global mode (Euler
/// buckling, Fig. 4) comes first; the plain most negative eigenvector of H is usually a local
/// fold of compressed cells, which leads the solver to a crumpled shape.
///   H  n by n, K  n by n positive definite
/// Returns false when λ ≥ 0 or Lanczos does not converge.
bool bucklingMode(const Eigen::SparseMatrix<double>& H, const Eigen::SparseMatrix<double>& K,
                  Eigen::VectorXd* mode);

/// Smallest eigenvalue of the symmetric H by Lanczos; NaN when it does not converge.
double smallestEigenvalue(const Eigen::SparseMatrix<double>& H);

}  // namespace defvol
