#pragma once
// A planned path re-checked from scratch: a fresh solver and the caller's fresh world, nothing
// shared with the planner's caches or workspaces. Stronger than the planner's own check before
// it calls a path solved (path_states.h), which trusts its solver's verdicts: here every state
// is re-minimized from a perturbed copy of its shape and must come back to it, and its stability
// is decided again by a factorization of the exact Hessian.
#include <string>
#include <vector>

#include "planning/local_planner.h"

namespace defvol {

/// The problems of a dense path, one sentence each ("state 12 of 300: ..."); none when every
/// promise holds: it begins at the start and ends at the goal; every state is an equilibrium
/// (re-minimized from its shape moved by up to 1 % of the section spacing per coordinate, the
/// solver returns within a tenth of the step bound and to the same energy within 1e-6), stable,
/// within the elastic limits, with no inverted cell and no self-intersection, clear of the
/// obstacles by the margin; and no mass moves more than the step bound between states.
///   world  the problem's obstacles, not yet given a lattice (it gets the problem's)
///   step_bound  stepBound(spacing, resolution) of the plan [m]
std::vector<std::string> recheckPath(const PlanningProblem& problem, CollisionWorld& world,
                                     double step_bound, const std::vector<PathState>& path);

}  // namespace defvol
