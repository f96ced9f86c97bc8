// Newton's method on the free masses.
//
// Each iteration first factorizes the exact Hessian; when it is positive definite (always, near a
// stable minimum) the step is the exact Newton step with an Armijo line search, and convergence
// is quadratic. Otherwise every spring's Hessian is made positive semidefinite (SolverSettings::
// psd_model) and the sum, factorized, gives a descent step; a full step is extended by doubling
// while the energy keeps falling. Projection alone converges only linearly: the clamped negative
// curvature of bent angular springs makes the model too stiff (measured: 19–98 iterations against
// 5–52 for the exact-first hybrid on the same constraints). When the next iterate is still
// indefinite, the solver switches to a trust region: Steihaug–Toint CG on the exact Hessian,
// preconditioned by the factorized model, which follows negative curvature to the region's edge.
// Right after a full exact step, the previous factorization is reused for chord steps while they
// at least halve the largest force (measured: median 1.02 → 0.83 ms on the benchmark).

#include <cmath>

#include "body/energy.h"
#include "solve/line_search.h"
#include "solve/minimize_internal.h"

namespace defvol::detail {

namespace {

struct SteihaugStep {
  Eigen::VectorXd p;
  double m_norm = 0.0;  // ‖p‖_M
  bool boundary = false;
  bool negative_curvature = false;  // CG met dᵀHd ≤ 0: H is indefinite here
};

// Steihaug–Toint truncated CG (Nocedal & Wright, Alg. 7.2) on min gᵀp + ½ pᵀHp, ‖p‖_M ≤ radius,
// preconditioned by the factorized semidefinite model M. Where H has negative curvature, CG
// meets it and goes to the boundary along it: the model cannot see that direction, H can.
SteihaugStep steihaug(const Eigen::SparseMatrix<double>& H, const SkylineLdlt& M,
                      const Eigen::VectorXd& g, double radius) {
  SteihaugStep out;
  const Eigen::Index n = g.size();
  Eigen::VectorXd p = Eigen::VectorXd::Zero(n), r = g, z = M.solve(r), d = -z;
  double rz = r.dot(z);
  double pp = 0.0, pd = 0.0, dd = rz;  // pᵀMp, pᵀMd, dᵀMd by the usual recurrences
  const double stop = 1e-3 * std::sqrt(std::max(rz, 0.0));
  auto toBoundary = [&](double* m_norm) {
    // τ ≥ 0 with ‖p + τ d‖²_M = radius².
    const double disc = pd * pd + dd * (radius * radius - pp);
    const double tau = (-pd + std::sqrt(std::max(disc, 0.0))) / dd;
    *m_norm = radius;
    return Eigen::VectorXd(p + tau * d);
  };
  for (int j = 0; j < 50; ++j) {
    const Eigen::VectorXd Hd = H * d;
    const double kappa = d.dot(Hd);
    if (!(kappa > 0.0)) {
      out.p = toBoundary(&out.m_norm);
      out.boundary = true;
      out.negative_curvature = true;
      return out;
    }
    const double alpha = rz / kappa;
    const double pp_next = pp + 2.0 * alpha * pd + alpha * alpha * dd;
    if (pp_next >= radius * radius) {
      out.p = toBoundary(&out.m_norm);
      out.boundary = true;
      return out;
    }
    p += alpha * d;
    r += alpha * Hd;
    z = M.solve(r);
    const double rz_next = r.dot(z);
    pp = pp_next;
    if (std::sqrt(std::max(rz_next, 0.0)) <= stop)
      break;
    const double beta = rz_next / rz;
    pd = beta * (pd + alpha * dd);
    dd = rz_next + beta * beta * dd;
    d = -z + beta * d;
    rz = rz_next;
  }
  out.p = p;
  out.m_norm = std::sqrt(pp);
  return out;
}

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

// One trust-region step on the exact Hessian ws.H, preconditioned by the factorized model in
// ws.ldlt: up to 12 tries, shrinking the radius after each rejection. Returns false when none
// lowers the energy.
bool trustRegionStep(const Lattice& lattice, Workspace& ws, const Eigen::VectorXd& g,
                     double& radius, bool& met_negative_curvature, Iterate& it, Positions& trial) {
  if (radius <= 0.0)
    radius = std::sqrt(std::max(g.dot(ws.ldlt.solve(g)), 0.0));
  for (int attempt = 0; attempt < 12; ++attempt) {
    const SteihaugStep s = steihaug(ws.H, ws.ldlt, g, radius);
    met_negative_curvature = s.negative_curvature;
    const double predicted = -(g.dot(s.p) + 0.5 * s.p.dot(ws.H * s.p));
    trial = it.X;
    ws.reduced.scatterAdd(s.p, 1.0, trial);
    const double e = energy(lattice, trial);
    ++it.evaluations;
    const double actual = it.energy - e;
    if (std::isfinite(e) && predicted > 0.0 && actual > 1e-4 * predicted) {
      const double rho = actual / predicted;
      if (rho > 0.75 && s.boundary)
        radius *= 2.0;
      if (rho < 0.25)
        radius = 0.25 * s.m_norm;
      it.X = trial;
      it.energy = energyAndGradient(lattice, it.X, it.G);
      ++it.evaluations;
      return true;
    }
    radius = 0.25 * s.m_norm;
  }
  return false;
}

// Indefinite iterations taken as line-search steps on the semidefinite model before switching
// to the trust region. One: most cold starts leave the indefinite region in a single model step
// (measured: median 5 iterations either way), and those that do not are the ones that creep
// along directions the model cannot see (p95 45 iterations with line search only, 23 with the
// switch; benchmark of 100 constraints).
constexpr int kLineSearchIndefiniteSteps = 1;

namespace {

/// The energy at X + alpha·step (free masses), the trial shape left in `trial`.
double energyAlong(const Lattice& lattice, const ReducedHessian& reduced, Iterate& it,
                   const Eigen::VectorXd& step, double alpha, Positions& trial) {
  trial = it.X;
  reduced.scatterAdd(step, alpha, trial);
  ++it.evaluations;
  return energy(lattice, trial);
}

/// Moves the iterate by alpha·step and evaluates it.
void take(const Lattice& lattice, const ReducedHessian& reduced, const Eigen::VectorXd& step,
          double alpha, Iterate& it) {
  reduced.scatterAdd(step, alpha, it.X);
  it.energy = energyAndGradient(lattice, it.X, it.G);
  ++it.evaluations;
}

/// The factorization of the last exact step's Hessian is still a good model right after a full
/// Newton step: one solve instead of an assembly and a factorization. True when the full step
/// lowered the energy enough and was taken; `again` says whether to keep chording (only while
/// the step at least halves the largest force). `step` is left holding the step tried.
bool chordStep(const Lattice& lattice, Workspace& ws, const Eigen::VectorXd& g, Iterate& it,
               Positions& trial, Eigen::VectorXd& step, bool& again) {
  const ReducedHessian& reduced = ws.reduced;
  step = -ws.ldlt.solve(g);
  const double slope = g.dot(step);
  const double force = freeForceNorm(reduced, it.G);
  if (!(slope < 0.0))
    return false;
  const double e = energyAlong(lattice, reduced, it, step, 1.0, trial);
  if (!std::isfinite(e) || e > it.energy + 1e-4 * slope)
    return false;
  take(lattice, reduced, step, 1.0, it);
  ++it.chord_steps;
  again = freeForceNorm(reduced, it.G) <= 0.5 * force;
  return true;
}

/// Armijo backtracking along step (the steepest descent when step is not a descent direction);
/// a full step of a model that was not the exact Hessian is then extended by doubling while the
/// energy keeps falling. The step length taken, or 0 when no step lowered the energy.
double lineSearchStep(const Lattice& lattice, const ReducedHessian& reduced,
                      const Eigen::VectorXd& g, Eigen::VectorXd step, bool exact, Iterate& it,
                      Positions& trial) {
  double slope = step.size() ? g.dot(step) : 0.0;
  if (!step.allFinite() || !(slope < 0.0)) {  // only a non-finite Hessian gets here
    step = -g;
    slope = -g.squaredNorm();
  }
  const LineSearchResult ls = backtrackingArmijo(
      [&](double alpha, double*) { return energyAlong(lattice, reduced, it, step, alpha, trial); },
      it.energy, slope, 1.0);
  if (!ls.ok)
    return 0.0;
  double alpha = ls.alpha, value = ls.value;
  if (!exact && alpha == 1.0) {
    for (int k = 0; k < 8; ++k) {
      const double e = energyAlong(lattice, reduced, it, step, 2.0 * alpha, trial);
      if (!(e < value))
        break;
      alpha *= 2.0;
      value = e;
    }
  }
  take(lattice, reduced, step, alpha, it);
  return alpha;
}

}  // namespace

DescentOutcome newtonDescent(const Lattice& lattice, Workspace& ws, double force_tolerance,
                             int max_iterations, Iterate& it) {
  const ReducedHessian& reduced = ws.reduced;
  Positions trial;
  double radius = 0.0;        // trust region of the indefinite phase, in the model's norm
  int indefinite_streak = 0;  // consecutive iterations whose exact Hessian was not definite
  bool chord = false;         // ws.ldlt holds the exact factorization at the previous iterate
  bool skip_exact = false;    // CG just met negative curvature

  for (;;) {
    if (DescentOutcome outcome; stopping(reduced, force_tolerance, max_iterations, it, &outcome))
      return outcome;

    const Eigen::VectorXd g = reduced.gather(it.G);
    // A failed chord step is the fallback direction if no factorization below succeeds.
    Eigen::VectorXd step;
    if (chord) {
      bool again = false;
      chord = false;
      if (chordStep(lattice, ws, g, it, trial, step, again)) {
        chord = again;
        continue;
      }
    }
    reduced.assemble(it.X, HessianModel::kExact, ws.H);
    // After CG has just met negative curvature, H one step away is almost surely indefinite
    // too: skip the factorization that would only find that out.
    const bool exact = !skip_exact && ws.ldlt.factorize(ws.H);
    skip_exact = false;
    if (!exact)
      ++it.indefinite_iterations;
    if (exact) {
      indefinite_streak = 0;
      step = -ws.ldlt.solve(g);
    } else if (indefinite_streak++ >= kLineSearchIndefiniteSteps) {
      reduced.assemble(it.X, ws.psd_model, ws.model);
      std::swap(ws.H, ws.model);  // factorizeProjected works on ws.H
      const bool ok = factorizeProjected(ws);
      std::swap(ws.H, ws.model);  // ws.H is the exact Hessian again, ws.ldlt the model's factor
      if (ok) {
        if (!trustRegionStep(lattice, ws, g, radius, skip_exact, it, trial))
          return DescentOutcome::kLineSearchFailed;
        ++it.trust_region_steps;
        continue;
      }
    } else {
      reduced.assemble(it.X, ws.psd_model, ws.H);
      if (factorizeProjected(ws))
        step = -ws.ldlt.solve(g);
    }
    const double alpha = lineSearchStep(lattice, reduced, g, std::move(step), exact, it, trial);
    if (alpha == 0.0)
      return DescentOutcome::kLineSearchFailed;
    chord = exact && alpha == 1.0;
  }
}

}  // namespace defvol::detail
