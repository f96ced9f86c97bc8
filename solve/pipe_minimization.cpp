#include "solve/pipe_minimization.h"

#include "body/initial_guess.h"

namespace defvol {

PipeMinimization minimizePipe(const Lattice& lattice, const PipeConstraint& constraint,
                              const SolverSettings& settings, const ShapeLimits& limits) {
  PipeMinimization m;
  m.fixed = constraint.fixedMasses(lattice);
  m.solve = minimize(lattice, m.fixed, hermiteGuess(lattice, constraint), settings);
  m.check = checkEquilibrium(lattice, m.fixed, m.solve.positions, limits, true);
  m.verdict = judgeShape(m.solve.status, &m.check.shape, limits,
                         StabilityCheck{m.check.stable, m.check.min_eigenvalue});
  return m;
}

}  // namespace defvol
