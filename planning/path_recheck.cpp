#include "planning/path_recheck.h"

#include <algorithm>
#include <random>

#include "planning/words.h"
#include "solve/configuration_check.h"
#include "solve/equilibrium_check.h"

namespace defvol {

namespace {

/// Why state s is not the stable, valid equilibrium it claims to be, or "".
std::string equilibriumProblem(const Lattice& lattice, ShapeSolver& solver,
                               const PlanningProblem& problem, const PathState& s,
                               double step_bound) {
  const FixedMasses fixed = s.configuration.constraint.fixedMasses(lattice);
  const SolveResult again = solver.solve(fixed, s.shape);
  if (!again.converged())
    return words("re-minimized, it does not converge (", toString(again.status), ")");
  const double moved = (again.positions - s.shape).rowwise().norm().maxCoeff();
  if (moved > 0.1 * step_bound)
    return words("re-minimized, it moves ", moved, " m: not an equilibrium");
  if (std::abs(again.energy - s.energy) > 1e-6 * std::max(1.0, std::abs(s.energy)))
    return words("re-minimized, its energy is ", again.energy, " J, not ", s.energy, " J");
  const EquilibriumReport r = checkEquilibrium(lattice, fixed, s.shape, problem.limits, false);
  return r.verdict.valid() ? "" : r.verdict.reasons.front();
}

/// For a stable state: "" when re-minimized from a disturbed copy of its shape it comes back,
/// else how far it went and the Hessian's smallest eigenvalue.
std::string marginality(const Lattice& lattice, ShapeSolver& solver, const PlanningProblem& problem,
                        const PathState& s, double step_bound, std::mt19937& rng) {
  const FixedMasses fixed = s.configuration.constraint.fixedMasses(lattice);
  std::uniform_real_distribution<double> noise(-0.01, 0.01);
  const double section = std::min(lattice.spacing()[1], lattice.spacing()[2]);
  Positions start = s.shape;
  for (Eigen::Index i = 0; i < start.size(); ++i)
    start.data()[i] += section * noise(rng);
  const SolveResult again = solver.solve(fixed, start);
  const double moved = (again.positions - s.shape).rowwise().norm().maxCoeff();
  if (again.converged() && moved <= 0.1 * step_bound)
    return "";
  const EquilibriumReport r = checkEquilibrium(lattice, fixed, s.shape, problem.limits, true);
  return words("disturbed by ", 0.01 * section, " m per coordinate, it goes ", moved,
               " m away (smallest eigenvalue ", r.min_eigenvalue, " N/m)");
}

}  // namespace

PathRecheck recheckPath(const PlanningProblem& problem, CollisionWorld& world, double step_bound,
                        const std::vector<PathState>& path) {
  PathRecheck out;
  std::vector<std::string>& problems = out.problems;
  if (path.size() < 2) {
    problems.push_back(words("the path has ", path.size(), " state(s)"));
    return out;
  }
  const Configuration &first = path.front().configuration, &last = path.back().configuration;
  if (!nearlySame(first.constraint, problem.start.constraint) ||
      (!problem.anchor && !nearlySame(first.pose, problem.start.pose)))
    problems.push_back("the path does not begin at the start");
  if (!nearlySame(last.constraint, problem.goal.constraint) ||
      (!problem.anchor && !nearlySame(last.pose, problem.goal.pose)))
    problems.push_back("the path does not end at the goal");

  const Result<Lattice> made = Lattice::create(problem.object);
  if (!made) {
    problems.push_back("the problem's lattice: " + made.error().message);
    return out;
  }
  const Lattice& lattice = made.value();
  world.setBody(lattice.cells(), lattice.rest());
  ShapeSolver solver(lattice, SolverSettings{});
  std::mt19937 rng(7);  // the same disturbances every time
  for (size_t k = 0; k < path.size(); ++k) {
    const PathState& s = path[k];
    const std::string state = words("state ", k, " of ", path.size(), ": ");
    const std::string why = equilibriumProblem(lattice, solver, problem, s, step_bound);
    if (!why.empty())
      problems.push_back(state + why);
    else if (const std::string m = marginality(lattice, solver, problem, s, step_bound, rng);
             !m.empty())
      out.marginal.push_back(state + m);
    CollisionWorld::Placed placed = world.at(s.shape, s.configuration.pose);
    if (placed.inCollision(problem.clearance)) {
      // Worded as check words it (the one verdict's reasons); the distance only when needed.
      const double clearance = placed.clearance(std::max(2.0 * problem.clearance, 1e-6));
      problems.push_back(state + collisionProblem(clearance, problem.clearance));
    }
    if (k > 0) {
      const PathState& p = path[k - 1];
      const double step =
          maxMassMotion(p.shape, p.configuration.pose, s.shape, s.configuration.pose);
      if (step > step_bound * (1.0 + 1e-12))
        problems.push_back(state + words("a mass moves ", step,
                                         " m from the state before, beyond the bound ", step_bound,
                                         " m"));
    }
  }
  return out;
}

}  // namespace defvol
