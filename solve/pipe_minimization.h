#pragma once
// One minimum-energy shape of a pipe held by a five-parameter constraint, from the Hermite guess,
// with its checks and verdict: what `defvol minimize` and the Python module's minimize() compute.
#include "body/fixed_masses.h"
#include "body/lattice.h"
#include "body/pipe_constraint.h"
#include "solve/equilibrium_check.h"
#include "solve/shape_checks.h"
#include "solve/shape_solver.h"
#include "solve/verdict.h"

namespace defvol {

struct PipeMinimization {
  FixedMasses fixed;        ///< face A at rest, face B where the constraint puts it
  SolveResult solve;        ///< positions #N by 3, energy, status
  EquilibriumReport check;  ///< limits, inversion, self-intersection, stability
  Verdict verdict;          ///< of the solve and the check together
};

/// Minimizes from hermiteGuess(lattice, constraint) and checks the shape against the limits.
/// Assumes constraint.validate(lattice) and the settings' and limits' own validate() passed.
PipeMinimization minimizePipe(const Lattice& lattice, const PipeConstraint& constraint,
                              const SolverSettings& settings, const ShapeLimits& limits);

}  // namespace defvol
