#pragma once
// The dense path as the planner hands it out: joining the replayed edges into one sequence of
// states, measuring it, and checking it against what the planner promises before it is called
// a solution (a path that breaks a promise is a bug, never "solved").
#include <string>
#include <vector>

#include "planning/local_planner.h"

namespace defvol {

class PlanningWorkers;

/// Appends an edge's replayed states to a dense path. The first state of a segment repeats the
/// last one already on the path when both are the same waypoint in the same shape at the same
/// place; it is dropped then, and only then: a state with the same shape elsewhere (a rigid move
/// between two placements of one deformation) is a step of the path.
void appendSegment(std::vector<PathState>& path, std::vector<PathState> segment);

/// Per obstacle, whether an anchored face A rests against it: some mass of face A (which never
/// moves) is within one spacing along the pipe plus the margin of it. All false for a free
/// object. Sets the world's lattice.
std::vector<bool> anchorBase(const PlanningProblem& problem, const Lattice& lattice,
                             CollisionWorld& world);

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

/// Why the path breaks a promise of the planner — a step longer than the step bound, a state
/// whose shape breaks the limits or has inverted or self-intersecting cells, a state nearer
/// than the margin to an obstacle, a constraint or position outside the bounds, ends that are not
/// the start and the goal — or "" when it keeps them all.
/// The states are checked on the workers when there are some; the first problem in path order is
/// reported either way.
std::string pathProblem(PlanningContext& ctx, const std::vector<PathState>& path,
                        const PathMeasures& measures, PlanningWorkers* workers = nullptr);

}  // namespace defvol
