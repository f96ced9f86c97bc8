#pragma once
// Shared by the solver files: the per-constraint workspace and the two descent loops.

#include <Eigen/SparseCholesky>

#include "sim/minimize.h"
#include "sim/reduced_hessian.h"

namespace defvol::detail {

struct Workspace {
  std::vector<bool> fixed;
  ReducedHessian reduced;
  Eigen::SparseMatrix<double> H;  // pattern of `reduced`, values overwritten per assembly
  // Natural ordering: the lattice index runs along the pipe, so H is already banded (half-bandwidth
  // about 3·ny·nz·2 unknowns) and AMD only adds fill (measured: nnz(L) 15237 with AMD, 13815
  // natural).
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>, Eigen::Lower, Eigen::NaturalOrdering<int>>
      ldlt;
  bool analyzed = false;
  Eigen::SparseMatrix<double> rest_stiffness;  // exact Hessian at rest, built on first saddle

  Workspace(const Lattice& lattice, std::vector<bool> mask)
      : fixed(std::move(mask)), reduced(lattice, fixed), H(reduced.pattern()) {}
};

/// The evolving iterate of a solve.
struct Iterate {
  Positions X;  // #N by 3
  Positions G;  // #N by 3 gradient at X
  double energy = 0.0;
  int iterations = 0;
  int evaluations = 0;
};

enum class DescentOutcome { kConverged, kIterationLimit, kLineSearchFailed };

/// Descends until max |g_free| ≤ force_tolerance or `iterations` reaches max_iterations.
DescentOutcome newtonDescent(const Lattice& lattice, Workspace& ws, double force_tolerance,
                             int max_iterations, Iterate& it);
DescentOutcome conjugateGradientDescent(const Lattice& lattice, Workspace& ws,
                                        double force_tolerance, int max_iterations, Iterate& it);

/// Largest force on a free mass.
double freeForceNorm(const ReducedHessian& reduced, const Positions& G);

}  // namespace defvol::detail
