#pragma once
// Shared by the solver files: the per-constraint workspace and the two descent loops.

#include "solve/reduced_hessian.h"
#include "solve/shape_solver.h"
#include "solve/skyline_ldlt.h"

namespace defvol::detail {

struct Workspace {
  std::vector<bool> fixed;
  ReducedHessian reduced;
  Eigen::SparseMatrix<double> H;      // pattern of `reduced`, values overwritten per assembly
  Eigen::SparseMatrix<double> model;  // the semidefinite model, same pattern
  // The lattice index runs along the pipe, so H is banded in its natural order: no reordering,
  // and the envelope is analyzed once here, for every factorization of every solve.
  SkylineLdlt ldlt;
  HessianModel psd_model = HessianModel::kGaussNewton;
  Eigen::SparseMatrix<double> rest_stiffness;  // exact Hessian at rest, built on first saddle

  Workspace(const Lattice& lattice, std::vector<bool> mask)
      : fixed(std::move(mask)),
        reduced(lattice, fixed),
        H(reduced.pattern()),
        model(reduced.pattern()) {
    ldlt.analyzePattern(H);
  }
};

/// The evolving iterate of a solve.
struct Iterate {
  Positions X;  // #N by 3
  Positions G;  // #N by 3 gradient at X
  double energy = 0.0;
  int iterations = 0;
  int evaluations = 0;
  int indefinite_iterations = 0;  // Newton: exact Hessian not positive definite
  int trust_region_steps = 0;     // Newton: of those, steps taken by the trust region
  int chord_steps = 0;            // Newton: steps on the previous iterate's factorization
};

enum class DescentOutcome { kConverged, kIterationLimit, kLineSearchFailed };

/// Descends until max |g_free| ≤ force_tolerance or `iterations` reaches max_iterations.
DescentOutcome newtonDescent(const Lattice& lattice, Workspace& ws, double force_tolerance,
                             int max_iterations, Iterate& it);
DescentOutcome conjugateGradientDescent(const Lattice& lattice, Workspace& ws,
                                        double force_tolerance, int max_iterations, Iterate& it);

/// Largest force on a free mass.
double freeForceNorm(const ReducedHessian& reduced, const Positions& G);

/// The stopping rule both solvers share, checked at the top of every iteration: true with
/// *outcome set when the force is within tolerance or the iterations are used up; otherwise
/// counts the iteration about to start.
inline bool stopping(const ReducedHessian& reduced, double force_tolerance, int max_iterations,
                     Iterate& it, DescentOutcome* outcome) {
  if (freeForceNorm(reduced, it.G) <= force_tolerance) {
    *outcome = DescentOutcome::kConverged;
    return true;
  }
  if (it.iterations >= max_iterations) {
    *outcome = DescentOutcome::kIterationLimit;
    return true;
  }
  ++it.iterations;
  return false;
}

}  // namespace defvol::detail
