#include "planning/path_measures.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "planning/planning_workers.h"

namespace defvol {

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
