#pragma once
// What the report says of a dense path: its largest step, its clearances at the states and a
// lower bound between them, per obstacle, with an anchored face's base left out.
#include <vector>

#include "planning/local_planner.h"

namespace defvol {

class PlanningWorkers;

/// Per obstacle, whether an anchored face A rests against it: some mass of face A (which never
/// moves) is within one spacing along the pipe plus the margin of it. All false for a free
/// object. Sets the world's lattice.
std::vector<bool> anchorBase(const PlanningProblem& problem, const Lattice& lattice,
                             CollisionWorld& world);

/// The smallest of per-obstacle clearances, leaving out those marked as the anchor's base
/// (base may be shorter: obstacles beyond it are not a base), at most cap (cap when none is left).
double clearanceBesidesTheBase(const std::vector<double>& per_obstacle,
                               const std::vector<bool>& base, double cap);

/// What the report says of a dense path.
struct PathMeasures {
  double max_step = 0.0;  ///< largest mass motion between consecutive states [m]
  /// Smallest clearance over the states, obstacles marked as the anchor's base left out [m]
  /// (at most the cap; the cap when there are no other obstacles).
  double min_clearance = 0.0;
  /// A lower bound of the clearance between consecutive states, with every mass moving on a
  /// straight line from one state to the next: min over steps of (c_k + c_k+1 − step_k) / 2,
  /// the distance to an obstacle being 1-Lipschitz [m].
  double min_clearance_between = 0.0;
  std::vector<double> clearance_by_obstacle;  ///< smallest over the states, per obstacle [m]
};

/// Measures the path with clearances capped at `cap` [m], the states' clearances on the workers
/// when there are some (the same numbers either way).
PathMeasures measurePath(PlanningContext& ctx, const std::vector<PathState>& path, double cap,
                         PlanningWorkers* workers = nullptr);

}  // namespace defvol
