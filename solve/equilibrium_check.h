#pragma once
// Everything that decides whether a minimized shape is one a real pipe can be held in: the
// elastic limits, no inverted cell, no self-intersection, and a stable equilibrium.

#include "body/fixed_masses.h"
#include "solve/shape_checks.h"
#include "solve/verdict.h"

namespace defvol {

struct EquilibriumReport {
  ShapeReport shape;
  bool stable = false;
  double min_eigenvalue = 0.0;  ///< of the reduced Hessian [N/m]; NaN when not computed
  bool within_limits = false;
  /// As an equilibrium (judgeShape of a converged solve): within limits, no inverted cell, no
  /// self-intersection, stable; and why not.
  Verdict verdict;
};

///   X  #N by 3 shape (normally a solver's result for `fixed`)
///   compute_min_eigenvalue  also report λ_min (a few dozen sparse solves); stability alone is
///                           one factorization
EquilibriumReport checkEquilibrium(const Lattice& lattice, const FixedMasses& fixed,
                                   const Positions& X, const ShapeLimits& limits,
                                   bool compute_min_eigenvalue);

}  // namespace defvol
