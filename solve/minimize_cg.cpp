// Nonlinear conjugate gradient, Polak–Ribière+ (the paper's §2.4 method; our reference baseline).

#include <algorithm>
#include <cmath>

#include "body/energy.h"
#include "solve/line_search.h"
#include "solve/minimize_internal.h"

namespace defvol::detail {

DescentOutcome conjugateGradientDescent(const Lattice& lattice, Workspace& ws,
                                        double force_tolerance, int max_iterations, Iterate& it) {
  const ReducedHessian& reduced = ws.reduced;
  const int restart_every = std::max(1, reduced.size());
  const double spacing = *std::min_element(lattice.spacing().begin(), lattice.spacing().end());

  Eigen::VectorXd g = reduced.gather(it.G);
  Eigen::VectorXd d = -g;
  double prev_alpha = 0.0, prev_slope = 0.0;
  int since_restart = 0;
  bool restarted_after_failure = false;
  Positions trial_x, trial_g;

  for (;;) {
    if (DescentOutcome outcome; stopping(reduced, force_tolerance, max_iterations, it, &outcome))
      return outcome;

    double slope = g.dot(d);
    if (!(slope < 0.0)) {  // not a descent direction: restart on steepest descent
      d = -g;
      slope = -g.squaredNorm();
      since_restart = 0;
    }
    // First step moves the fastest mass a tenth of a spacing; later ones reuse the last step's
    // decrease (Nocedal & Wright eq. 3.60), capped so one step never moves a mass a full spacing.
    const double dmax = d.cwiseAbs().maxCoeff();
    double alpha0 = prev_alpha > 0.0 ? prev_alpha * prev_slope / slope : 0.1 * spacing / dmax;
    alpha0 = std::min(alpha0, spacing / dmax);

    auto phi = [&](double alpha, double* out_slope) {
      trial_x = it.X;
      reduced.scatterAdd(d, alpha, trial_x);
      const double e = energyAndGradient(lattice, trial_x, trial_g);
      if (out_slope && std::isfinite(e))
        *out_slope = reduced.gather(trial_g).dot(d);
      return e;
    };
    const LineSearchResult ls = strongWolfe(phi, it.energy, slope, alpha0);
    it.evaluations += ls.evaluations;
    if (!ls.ok) {
      if (restarted_after_failure || since_restart == 0)
        return DescentOutcome::kLineSearchFailed;
      restarted_after_failure = true;
      d = -g;
      since_restart = 0;
      prev_alpha = 0.0;
      continue;
    }
    restarted_after_failure = false;
    // strongWolfe's accepted step is the last one evaluated, so trial_* hold its state.
    std::swap(it.X, trial_x);
    std::swap(it.G, trial_g);
    it.energy = ls.value;

    const Eigen::VectorXd g_new = reduced.gather(it.G);
    double beta = g_new.dot(g_new - g) / g.squaredNorm();
    if (!(beta > 0.0) || ++since_restart >= restart_every) {
      beta = 0.0;
      since_restart = 0;
    }
    d = -g_new + beta * d;
    g = g_new;
    prev_alpha = ls.alpha;
    prev_slope = slope;
  }
}

}  // namespace defvol::detail
