#include "planning/path_check.h"

#include <cassert>
#include <cmath>

#include "planning/planning_workers.h"
#include "planning/words.h"
#include "solve/configuration_check.h"
#include "solve/shape_checks.h"

namespace defvol {

namespace {

/// Why one state of a path breaks a promise of the planner, or "".
std::string stateProblem(PlanningContext& ctx, const PathState& s) {
  const PlanningProblem& problem = ctx.problem();
  if (!problem.bounds.contains(s.configuration.constraint))
    return "its constraint is outside the bounds";
  if (!problem.anchor &&
      !problem.bounds.contains(Eigen::Vector3d(s.configuration.pose.translation())))
    return "its position is outside the bounds";
  if (!s.shape.allFinite() || !std::isfinite(s.energy))
    return "its shape or energy is not finite";
  const ShapeReport shape = checkShape(ctx.lattice(), s.shape);
  const Verdict verdict = judgeShape(SolveStatus::kConverged, &shape, problem.limits);
  if (!verdict.valid())
    return verdict.reasons.front();
  if (!ctx.collisionFree(s.shape, s.configuration.pose))
    return collisionProblem(ctx.clearance(s.shape, s.configuration.pose, 1.0), problem.clearance);
  return "";
}

}  // namespace

std::string pathProblem(PlanningContext& ctx, const std::vector<PathState>& path,
                        const PathMeasures& measures, PlanningWorkers* workers) {
  if (path.size() < 2)
    return words("the path has ", path.size(), " state(s)");
  const PlanningProblem& problem = ctx.problem();
  const double bound = ctx.stepBound();
  // The local planner accepts a step when it moves no mass further than the bound; the replay
  // repeats its arithmetic, so the only slack needed is the round-off of the comparison.
  if (measures.max_step > bound * (1.0 + 1e-9))
    return words("a step moves a mass ", measures.max_step, " m, beyond the step bound ", bound,
                 " m");
  const PathState &first = path.front(), &last = path.back();
  if (!nearlySame(first.configuration.constraint, problem.start.constraint) ||
      (!problem.anchor && !nearlySame(first.configuration.pose, problem.start.pose)))
    return "the path does not begin at the start";
  if (!nearlySame(last.configuration.constraint, problem.goal.constraint) ||
      (!problem.anchor && !nearlySame(last.configuration.pose, problem.goal.pose)))
    return "the path does not end at the goal";
  std::vector<std::string> problems(path.size());
  forEach(workers, ctx, path.size(),
          [&](PlanningContext& c, size_t k) { problems[k] = stateProblem(c, path[k]); });
  for (size_t k = 0; k < path.size(); ++k)
    if (!problems[k].empty())
      return words("state ", k, " of ", path.size(), ": ", problems[k]);
  return "";
}

/// Per obstacle, whether an anchored face A rests against it: within one spacing along the
/// pipe of a mass of face A (which never moves).
}  // namespace defvol
