#include "planning/path_states.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>

#include "planning/planning_workers.h"
#include "planning/words.h"
#include "sim/configuration_check.h"
#include "sim/shape_checks.h"

namespace defvol {

namespace {

/// Two states that are the same configuration in the same shape: replaying an edge to its end
/// and starting the next edge at its node give the same waypoint, up to the round-off of a
/// pose stored as a quaternion.
bool sameState(const PathState& p, const PathState& q) {
  constexpr double kRoundOff = 1e-12;  // [m] of mass motion
  return p.shape.rows() == q.shape.rows() &&
         maxMassMotion(p.shape, p.configuration.pose, q.shape, q.configuration.pose) <= kRoundOff;
}

}  // namespace

void appendSegment(std::vector<PathState>& path, std::vector<PathState> segment) {
  for (PathState& s : segment) {
    if (!path.empty() && sameState(path.back(), s))
      continue;
    path.push_back(std::move(s));
  }
}

PathMeasures measurePath(PlanningContext& ctx, const std::vector<PathState>& path, double cap,
                         PlanningWorkers* workers) {
  PathMeasures m;
  const std::vector<bool>& base = ctx.problem().anchor_base;
  const size_t obstacles = static_cast<size_t>(ctx.world().obstacleCount());
  // Per state, its clearance to each obstacle (the costly part: hulls grown by the cap).
  std::vector<std::vector<double>> clearances(path.size());
  if (obstacles > 0)
    forEach(workers, ctx, path.size(), [&](PlanningContext& c, size_t k) {
      c.world().updateLattice(path[k].shape, path[k].configuration.pose);
      clearances[k] = c.world().clearances(cap);
    });
  m.clearance_by_obstacle.assign(obstacles, cap);
  m.min_clearance = cap;
  m.min_clearance_between = cap;
  double previous = cap;
  for (size_t k = 0; k < path.size(); ++k) {
    const PathState& s = path[k];
    double here = cap;
    for (size_t o = 0; o < clearances[k].size(); ++o) {
      m.clearance_by_obstacle[o] = std::min(m.clearance_by_obstacle[o], clearances[k][o]);
      if (o >= base.size() || !base[o])
        here = std::min(here, clearances[k][o]);
    }
    m.min_clearance = std::min(m.min_clearance, here);
    if (k > 0) {
      const PathState& p = path[k - 1];
      const double step =
          maxMassMotion(p.shape, p.configuration.pose, s.shape, s.configuration.pose);
      m.max_step = std::max(m.max_step, step);
      m.min_clearance_between = std::min(m.min_clearance_between, 0.5 * (previous + here - step));
    }
    previous = here;
  }
  return m;
}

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
  const ShapeVerdict verdict = judgeShape(SolveStatus::kConverged, &shape, problem.limits);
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
std::vector<bool> anchorBase(const PlanningProblem& problem, const Lattice& lattice,
                             CollisionWorld& world) {
  std::vector<bool> base(static_cast<size_t>(world.obstacleCount()), false);
  if (!problem.anchor || base.empty())
    return base;
  // Face A alone, as a slab a thousandth of a spacing thick: its clearance per obstacle.
  LatticeSettings face = problem.object;
  face.dims[0] = 2;
  face.spacing[0] = 1e-3 * lattice.spacing()[0];
  const Result<Lattice> slab = Lattice::create(face);
  assert(slab.ok() && "a valid lattice's face is a valid lattice");
  world.setLattice(slab.value());
  world.updateLattice(slab.value().rest(), *problem.anchor);
  const double reach = lattice.spacing()[0] + problem.clearance;
  const std::vector<double> c = world.clearances(2.0 * reach);
  world.setLattice(lattice);  // the slab goes out of scope
  for (size_t o = 0; o < base.size(); ++o)
    base[o] = c[o] <= reach;
  return base;
}

}  // namespace defvol
