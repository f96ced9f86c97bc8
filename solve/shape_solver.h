#pragma once
// Minimum-energy shapes under fixed-mass constraints (paper §2.4).
//
// Two solvers stop on the same rule so their times compare: the largest force on a free mass,
// max |∂E/∂x_free|, at most tolerance × Lattice::forceScale(), or the iteration cap.
// - Newton (the default): per-spring Hessians made positive semidefinite, a sparse LDLᵀ whose
//   symbolic analysis is done once per lattice and set of fixed masses, an Armijo line search that
//   never leaves the energy's domain.
// - Nonlinear conjugate gradient, Polak–Ribière+ with restarts and a strong-Wolfe line search: the
//   paper's method, kept as the reference baseline.
// A converged shape must also be a stable equilibrium: when the exact reduced Hessian has a
// negative eigenvalue (a saddle, like the straight compressed pipe of Fig. 4), the solver steps
// along a direction of negative curvature and continues, up to max_saddle_escapes times.

#include <memory>
#include <string>

#include "body/energy.h"
#include "body/fixed_masses.h"
#include "body/lattice.h"

namespace defvol {

namespace detail {
struct Workspace;
}

enum class SolverKind { kNewton, kConjugateGradient };
const char* toString(SolverKind kind);
/// "newton" or "cg".
Result<SolverKind> solverKindFromString(const std::string& name);
/// Newton's model where the exact Hessian is indefinite: "gauss-newton" or "eigen-clamped".
Result<HessianModel> psdModelFromString(const std::string& name);

enum class SolveStatus {
  kConverged,         ///< stopping rule met at a stable equilibrium
  kIterationLimit,    ///< cap reached first
  kLineSearchFailed,  ///< no step decreased the energy (round-off floor above the tolerance)
  kUnstable,          ///< converged, but still a saddle after max_saddle_escapes escapes
  kInvalidStart,      ///< the starting shape is outside the energy's domain
};
const char* toString(SolveStatus status);

struct SolverSettings {
  SolverKind kind = SolverKind::kNewton;
  double tolerance = 1e-6;  ///< on max |∂E/∂x_free| / Lattice::forceScale()
  int max_iterations = 0;   ///< 0: the kind's default (Newton 200, CG 50 000)
  /// Newton's semidefinite model where the exact Hessian is not positive definite.
  HessianModel psd_model = HessianModel::kGaussNewton;
  bool escape_saddles = true;
  int max_saddle_escapes = 8;

  int iterationCap() const;
  Status validate() const;
};

struct SolveResult {
  SolveStatus status = SolveStatus::kInvalidStart;
  int iterations = 0;      ///< Newton steps or CG iterations, over all saddle escapes
  int evaluations = 0;     ///< energy evaluations (with or without gradient)
  int saddle_escapes = 0;  ///< negative-curvature steps taken
  /// Newton only, over all saddle escapes: iterations whose exact Hessian was not positive
  /// definite (or skipped as surely indefinite), of those the trust-region steps, and the
  /// chord steps that reused the previous factorization. They tell where a solve's time goes.
  int indefinite_iterations = 0;
  int trust_region_steps = 0;
  int chord_steps = 0;
  double energy = 0.0;     ///< [J]
  double grad_norm = 0.0;  ///< max |∂E/∂x_free| [N]
  double seconds = 0.0;    ///< wall time of the solve
  Positions positions;     ///< #N by 3 final shape

  bool converged() const { return status == SolveStatus::kConverged; }
};

/// A minimizer bound to one lattice. It keeps, per set of fixed masses, the Hessian's sparsity
/// pattern and symbolic factorization, so repeated solves (a planner's samples, continuation
/// along an edge) pay for them once. Not thread-safe: use one per thread.
class ShapeSolver {
 public:
  ShapeSolver(const Lattice& lattice, SolverSettings settings);
  ~ShapeSolver();
  ShapeSolver(ShapeSolver&&) noexcept;
  ShapeSolver& operator=(ShapeSolver&&) noexcept;

  const SolverSettings& settings() const { return settings_; }
  const Lattice& lattice() const { return *lattice_; }

  /// Minimizes from start (a warm start: any shape; the fixed masses are moved to their targets
  /// first).
  ///   fixed  a validated constraint (FixedMasses::validate)
  ///   start  #N by 3 positions
  SolveResult solve(const FixedMasses& fixed, const Positions& start);

 private:
  detail::Workspace& workspaceFor(const FixedMasses& fixed);
  const Lattice* lattice_;
  SolverSettings settings_;
  std::unique_ptr<detail::Workspace> workspace_;
};

/// One-shot convenience: ShapeSolver(lattice, settings).solve(fixed, start).
SolveResult minimize(const Lattice& lattice, const FixedMasses& fixed, const Positions& start,
                     const SolverSettings& settings = {});

}  // namespace defvol
