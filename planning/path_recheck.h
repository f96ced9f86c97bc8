#pragma once
// A planned path re-checked from scratch: a fresh solver and the caller's fresh world, nothing
// shared with the planner's caches or workspaces. Stronger than the planner's own check before
// it calls a path solved (path_check.h), which trusts its solver's verdicts: here every state
// is re-minimized and must stay where it is, and its stability is decided again by a
// factorization of the exact Hessian.
#include <string>
#include <vector>

#include "planning/local_planner.h"

namespace defvol {

struct PathRecheck {
  /// Broken promises, one sentence each ("state 12 of 300: ..."). The promises: the path begins
  /// at the start and ends at the goal; every state is an equilibrium (re-minimized from its own
  /// shape, the solver stays within a tenth of the step bound, at the same energy within 1e-6),
  /// stable (the exact Hessian positive definite), within the elastic limits, with no inverted
  /// cell and no self-intersection, clear of the obstacles by the margin; no mass moves more
  /// than the step bound between consecutive states.
  std::vector<std::string> problems;
  /// Stable states that a small disturbance sends to another equilibrium: re-minimized from the
  /// shape moved by up to 1 % of the section spacing per coordinate, the solver ends more than a
  /// tenth of the step bound away. Not a broken promise (the planner promises stability, not a
  /// margin of it), but a state near a snap-through: each sentence gives the distance and the
  /// Hessian's smallest eigenvalue.
  std::vector<std::string> marginal;
  bool holdsUp() const { return problems.empty(); }
};

///   world  the problem's obstacles, not yet given a lattice (it gets the problem's)
///   step_bound  stepBound(spacing, resolution) of the plan [m]
PathRecheck recheckPath(const PlanningProblem& problem, CollisionWorld& world, double step_bound,
                        const std::vector<PathState>& path);

}  // namespace defvol
