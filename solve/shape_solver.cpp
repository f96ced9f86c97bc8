#include "solve/shape_solver.h"

#include <algorithm>
#include <cmath>

#include "body/energy.h"
#include "core/stopwatch.h"
#include "solve/minimize_internal.h"
#include "solve/stability.h"

namespace defvol {

using detail::DescentOutcome;
using detail::Iterate;
using detail::Workspace;

const char* toString(SolverKind kind) {
  return kind == SolverKind::kNewton ? "newton" : "cg";
}

Result<SolverKind> solverKindFromString(const std::string& name) {
  if (name == "newton")
    return SolverKind::kNewton;
  if (name == "cg")
    return SolverKind::kConjugateGradient;
  return Error{"unknown solver '" + name + "'; expected 'newton' or 'cg'"};
}

Result<HessianModel> psdModelFromString(const std::string& name) {
  if (name == "gauss-newton")
    return HessianModel::kGaussNewton;
  if (name == "eigen-clamped")
    return HessianModel::kEigenClamped;
  return Error{"expected 'gauss-newton' or 'eigen-clamped', got '" + name + "'"};
}

const char* toString(SolveStatus status) {
  switch (status) {
    case SolveStatus::kConverged:
      return "converged";
    case SolveStatus::kIterationLimit:
      return "iteration_limit";
    case SolveStatus::kLineSearchFailed:
      return "line_search_failed";
    case SolveStatus::kUnstable:
      return "unstable";
    case SolveStatus::kInvalidStart:
      return "invalid_start";
  }
  return "unknown";
}

int SolverSettings::iterationCap() const {
  if (max_iterations > 0)
    return max_iterations;
  return kind == SolverKind::kNewton ? 200 : 50000;
}

Status SolverSettings::validate() const {
  if (!std::isfinite(tolerance) || tolerance <= 0.0 || tolerance >= 1.0) {
    return Error{
        "solver tolerance must lie in (0, 1) (it is relative to the lattice's force scale), got " +
        formatNumber(tolerance)};
  }
  if (max_iterations < 0)
    return Error{"max iterations must be >= 0 (0 picks the solver's default)"};
  if (psd_model == HessianModel::kExact)
    return Error{
        "the Newton solver's fallback model must be semidefinite (gauss-newton or eigen-clamped)"};
  if (max_saddle_escapes < 0)
    return Error{"max saddle escapes must be >= 0"};
  return Ok{};
}

double detail::freeForceNorm(const ReducedHessian& reduced, const Positions& G) {
  double m = 0.0;
  for (int mass : reduced.freeMasses())
    m = std::max(m, G.row(mass).cwiseAbs().maxCoeff());
  return m;
}

ShapeSolver::ShapeSolver(const Lattice& lattice, SolverSettings settings)
    : lattice_(&lattice), settings_(settings) {}
ShapeSolver::~ShapeSolver() = default;
ShapeSolver::ShapeSolver(ShapeSolver&&) noexcept = default;
ShapeSolver& ShapeSolver::operator=(ShapeSolver&&) noexcept = default;

Workspace& ShapeSolver::workspaceFor(const FixedMasses& fixed) {
  std::vector<bool> mask = fixed.mask(lattice_->massCount());
  if (!workspace_ || workspace_->fixed != mask) {
    workspace_ = std::make_unique<Workspace>(*lattice_, std::move(mask));
  }
  workspace_->psd_model = settings_.psd_model;
  return *workspace_;
}

namespace {

// One step along a direction of negative curvature d (free DOFs) from a saddle: the sign and
// length that lower the energy most among a few trials, starting where the fastest mass moves a
// quarter of the smallest spacing. Returns false when no trial lowers the energy.
bool escapeSaddle(const Lattice& lattice, const ReducedHessian& reduced, const Eigen::VectorXd& d,
                  Iterate& it) {
  const double spacing = *std::min_element(lattice.spacing().begin(), lattice.spacing().end());
  const double dmax = d.cwiseAbs().maxCoeff();
  if (!(dmax > 0.0))
    return false;
  double best = it.energy;
  Positions best_x;
  for (double sign : {1.0, -1.0}) {
    double alpha = 0.25 * spacing / dmax;
    for (int k = 0; k < 30; ++k, alpha *= 0.5) {
      Positions x = it.X;
      reduced.scatterAdd(d, sign * alpha, x);
      const double e = energy(lattice, x);
      ++it.evaluations;
      if (std::isfinite(e) && e < best) {
        best = e;
        best_x = std::move(x);
        break;
      }
    }
  }
  if (best_x.size() == 0)
    return false;
  it.X = std::move(best_x);
  it.energy = energyAndGradient(lattice, it.X, it.G);
  ++it.evaluations;
  return true;
}

}  // namespace

SolveResult ShapeSolver::solve(const FixedMasses& fixed, const Positions& start) {
  const Stopwatch watch;
  const Lattice& lattice = *lattice_;
  assert(start.rows() == lattice.massCount());
  Workspace& ws = workspaceFor(fixed);

  Iterate it;
  it.X = start;
  fixed.apply(it.X);
  it.energy = energyAndGradient(lattice, it.X, it.G);
  it.evaluations = 1;

  SolveResult r;
  const double force_tolerance = settings_.tolerance * lattice.forceScale();
  const int cap = settings_.iterationCap();
  if (!std::isfinite(it.energy)) {
    r.status = SolveStatus::kInvalidStart;
  } else {
    for (;;) {
      const DescentOutcome outcome =
          settings_.kind == SolverKind::kNewton
              ? detail::newtonDescent(lattice, ws, force_tolerance, cap, it)
              : detail::conjugateGradientDescent(lattice, ws, force_tolerance, cap, it);
      if (outcome == DescentOutcome::kIterationLimit) {
        r.status = SolveStatus::kIterationLimit;
        break;
      }
      if (outcome == DescentOutcome::kLineSearchFailed) {
        r.status = SolveStatus::kLineSearchFailed;
        break;
      }
      r.status = SolveStatus::kConverged;
      if (!settings_.escape_saddles)
        break;
      // Stable iff the exact Hessian's LDLᵀ has positive pivots: one factorization of the
      // analyzed envelope. Only a saddle pays for an eigensolver.
      ws.reduced.assemble(it.X, HessianModel::kExact, ws.H);
      if (ws.ldlt.factorize(ws.H))
        break;
      if (ws.rest_stiffness.size() == 0) {
        ws.rest_stiffness = ws.reduced.pattern();
        ws.reduced.assemble(lattice.rest(), HessianModel::kExact, ws.rest_stiffness);
      }
      // The buckling mode when there is one; otherwise H may be only semidefinite (then
      // analyzeStability decides) or Lanczos in K's metric did not converge (then H's own most
      // negative eigenvector).
      Eigen::VectorXd direction;
      if (!bucklingMode(ws.H, ws.rest_stiffness, &direction)) {
        const StabilityReport stability = analyzeStability(ws.H, false);
        if (stability.stable)
          break;
        direction = stability.direction;
      }
      if (r.saddle_escapes >= settings_.max_saddle_escapes || direction.size() == 0 ||
          !escapeSaddle(lattice, ws.reduced, direction, it)) {
        r.status = SolveStatus::kUnstable;
        break;
      }
      ++r.saddle_escapes;
    }
  }

  r.iterations = it.iterations;
  r.evaluations = it.evaluations;
  r.indefinite_iterations = it.indefinite_iterations;
  r.trust_region_steps = it.trust_region_steps;
  r.chord_steps = it.chord_steps;
  r.energy = it.energy;
  r.grad_norm = std::isfinite(it.energy) ? detail::freeForceNorm(ws.reduced, it.G) : it.energy;
  r.positions = std::move(it.X);
  r.seconds = watch.seconds();
  return r;
}

SolveResult minimize(const Lattice& lattice, const FixedMasses& fixed, const Positions& start,
                     const SolverSettings& settings) {
  return ShapeSolver(lattice, settings).solve(fixed, start);
}

}  // namespace defvol
