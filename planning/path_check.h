#pragma once
// The dense path checked against what the planner promises before it is called a solution: a
// path that breaks a promise is a bug, never "solved".
#include <string>
#include <vector>

#include "planning/local_planner.h"
#include "planning/path_measures.h"

namespace defvol {

class PlanningWorkers;

/// Why the path breaks a promise of the planner — a step longer than the step bound, a state
/// whose shape breaks the limits or has inverted or self-intersecting cells, a state nearer
/// than the margin to an obstacle, a constraint or position outside the bounds, ends that are not
/// the start and the goal — or "" when it keeps them all.
/// The states are checked on the workers when there are some; the first problem in path order is
/// reported either way.
std::string pathProblem(PlanningContext& ctx, const std::vector<PathState>& path,
                        const PathMeasures& measures, PlanningWorkers* workers = nullptr);

}  // namespace defvol
