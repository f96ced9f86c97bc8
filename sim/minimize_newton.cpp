// Newton's method on the free masses.
//
// Each iteration first factorizes the exact Hessian; when it is positive definite (always, near a
// stable minimum) the step is the exact Newton step, and convergence is quadratic. Otherwise each
// spring's Hessian is made positive semidefinite and summed, which guarantees a descent
// direction. Projection alone converges only linearly: clamping the negative curvature of bent
// angular springs makes the model too stiff (measured: 19–98 iterations against 5–52 for this
// hybrid on the same constraints). Where the projected model is too stiff, e.g. when drifting off
// a saddle, a full step is extended by doubling while the energy keeps falling.

#include <cmath>

#include "sim/energy.h"
#include "sim/line_search.h"
#include "sim/minimize_internal.h"

namespace defvol::detail {

namespace {

// Factorizes the projected Hessian, shifting its diagonal when it is only semidefinite (a free
// mass held by compressed springs alone has no transverse stiffness). Returns false when even a
// large shift fails, which only a non-finite H can cause.
bool factorizeProjected(Workspace& ws) {
  if (ws.ldlt.factorize(ws.H))
    return true;
  const double scale = ws.H.diagonal().cwiseAbs().maxCoeff();
  if (!std::isfinite(scale) || scale <= 0.0)
    return false;
  for (double shift = 1e-10 * scale; shift <= scale; shift *= 100.0) {
    if (ws.ldlt.factorize(ws.H, shift))
      return true;
  }
  return false;
}

}  // namespace

DescentOutcome newtonDescent(const Lattice& lattice, Workspace& ws, double force_tolerance,
                             int max_iterations, Iterate& it) {
  const ReducedHessian& reduced = ws.reduced;
  Positions trial;
  auto energyAt = [&](const Eigen::VectorXd& step, double alpha) {
    trial = it.X;
    reduced.scatterAdd(step, alpha, trial);
    ++it.evaluations;
    return energy(lattice, trial);
  };

  for (;;) {
    if (freeForceNorm(reduced, it.G) <= force_tolerance)
      return DescentOutcome::kConverged;
    if (it.iterations >= max_iterations)
      return DescentOutcome::kIterationLimit;
    ++it.iterations;

    const Eigen::VectorXd g = reduced.gather(it.G);
    Eigen::VectorXd step;
    reduced.assemble(lattice, it.X, HessianModel::kExact, ws.H);
    const bool exact = ws.ldlt.factorize(ws.H);
    if (exact) {
      step = -ws.ldlt.solve(g);
    } else {
      reduced.assemble(lattice, it.X, ws.psd_model, ws.H);
      if (factorizeProjected(ws))
        step = -ws.ldlt.solve(g);
    }
    double slope = step.size() ? g.dot(step) : 0.0;
    if (!step.allFinite() || !(slope < 0.0)) {  // only a non-finite Hessian gets here
      step = -g;
      slope = -g.squaredNorm();
    }

    const LineSearchResult ls = backtrackingArmijo(
        [&](double alpha, double*) { return energyAt(step, alpha); }, it.energy, slope, 1.0);
    if (!ls.ok)
      return DescentOutcome::kLineSearchFailed;
    double alpha = ls.alpha, value = ls.value;
    if (!exact && alpha == 1.0) {
      for (int k = 0; k < 8; ++k) {
        const double e = energyAt(step, 2.0 * alpha);
        if (!(e < value))
          break;
        alpha *= 2.0;
        value = e;
      }
    }
    reduced.scatterAdd(step, alpha, it.X);
    it.energy = energyAndGradient(lattice, it.X, it.G);
    ++it.evaluations;
  }
}

}  // namespace defvol::detail
