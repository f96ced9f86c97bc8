#include "solve/equilibrium_check.h"

#include "solve/reduced_hessian.h"
#include "solve/stability.h"

namespace defvol {

EquilibriumReport checkEquilibrium(const Lattice& lattice, const FixedMasses& fixed,
                                   const Positions& X, const ShapeLimits& limits,
                                   bool compute_min_eigenvalue) {
  EquilibriumReport r;
  r.shape = checkShape(lattice, X);
  const ReducedHessian reduced(lattice, fixed.mask(lattice.massCount()));
  Eigen::SparseMatrix<double> H = reduced.pattern();
  reduced.assemble(X, HessianModel::kExact, H);
  const StabilityReport s = analyzeStability(H, compute_min_eigenvalue);
  r.stable = s.stable;
  r.min_eigenvalue = s.min_eigenvalue;
  r.within_limits = r.shape.withinLimits(limits);
  r.verdict = judgeShape(SolveStatus::kConverged, &r.shape, limits,
                         StabilityCheck{r.stable, r.min_eigenvalue});
  return r;
}

}  // namespace defvol
