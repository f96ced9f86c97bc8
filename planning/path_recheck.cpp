#include "planning/path_recheck.h"

#include <algorithm>
#include <random>

#include "planning/words.h"
#include "sim/equilibrium_check.h"

namespace defvol {

namespace {

bool sameConstraint(const PipeConstraint& p, const PipeConstraint& q) {
  return p.x == q.x && p.y == q.y && p.z == q.z && p.theta == q.theta && p.phi == q.phi;
}

/// Why state s is not the stable, valid equilibrium it claims to be, or "".
std::string equilibriumProblem(const Lattice& lattice, ShapeSolver& solver,
                               const PlanningProblem& problem, const PathState& s,
                               double step_bound, std::mt19937& rng) {
  const FixedMasses fixed = s.configuration.constraint.fixedMasses(lattice);
  std::uniform_real_distribution<double> noise(-0.01, 0.01);
  const double section = std::min(lattice.spacing()[1], lattice.spacing()[2]);
  Positions start = s.shape;
  for (Eigen::Index i = 0; i < start.size(); ++i)
    start.data()[i] += section * noise(rng);
  const SolveResult again = solver.solve(fixed, start);
  if (!again.converged())
    return words("re-minimized, it does not converge (", toString(again.status), ")");
  const double moved = (again.positions - s.shape).rowwise().norm().maxCoeff();
  if (moved > 0.1 * step_bound)
    return words("re-minimized, it moves ", moved, " m: not an equilibrium");
  if (std::abs(again.energy - s.energy) > 1e-6 * std::max(1.0, std::abs(s.energy)))
    return words("re-minimized, its energy is ", again.energy, " J, not ", s.energy, " J");
  const EquilibriumReport r = checkEquilibrium(lattice, fixed, s.shape, problem.limits, false);
  if (!r.stable)
    return "it is not a stable equilibrium";
  if (!r.within_limits)
    return words("it is beyond the elastic limits (strain ", r.shape.strain_max, ")");
  if (r.shape.inverted_cells > 0)
    return words(r.shape.inverted_cells, " cell(s) inverted");
  if (r.shape.self_intersecting)
    return "it intersects itself";
  return "";
}

}  // namespace

std::vector<std::string> recheckPath(const PlanningProblem& problem, CollisionWorld& world,
                                     double step_bound, const std::vector<PathState>& path) {
  std::vector<std::string> problems;
  if (path.size() < 2)
    return {words("the path has ", path.size(), " state(s)")};
  if (!sameConstraint(path.front().configuration.constraint, problem.start.constraint))
    problems.push_back("the path does not begin at the start's constraint");
  if (!sameConstraint(path.back().configuration.constraint, problem.goal.constraint))
    problems.push_back("the path does not end at the goal's constraint");

  const Result<Lattice> made = Lattice::create(problem.object);
  if (!made)
    return {"the problem's lattice: " + made.error().message};
  const Lattice& lattice = made.value();
  world.setLattice(lattice);
  ShapeSolver solver(lattice, SolverSettings{});
  std::mt19937 rng(7);  // the same perturbations every time
  for (size_t k = 0; k < path.size(); ++k) {
    const PathState& s = path[k];
    const auto at = [&](const std::string& what) {
      problems.push_back(words("state ", k, " of ", path.size(), ": ", what));
    };
    if (const std::string why = equilibriumProblem(lattice, solver, problem, s, step_bound, rng);
        !why.empty())
      at(why);
    world.updateLattice(s.shape, s.configuration.pose);
    if (world.inCollision(problem.clearance))
      at(words("nearer an obstacle than the margin ", problem.clearance, " m"));
    if (k > 0) {
      const PathState& p = path[k - 1];
      const double step =
          maxMassMotion(p.shape, p.configuration.pose, s.shape, s.configuration.pose);
      if (step > step_bound * (1.0 + 1e-12))
        at(words("a mass moves ", step, " m from the state before, beyond the bound ", step_bound,
                 " m"));
    }
  }
  return problems;
}

}  // namespace defvol
