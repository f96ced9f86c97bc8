#pragma once
// From a loaded scenario to the objects the libraries work on.
#include "geometry/collision_world.h"
#include "planning/planner.h"
#include "scenario/scenario.h"

namespace defvol {

/// Adds every obstacle of the scenario to the world, in file order.
void addObstacles(const Scenario& scenario, CollisionWorld& world);

/// Plans `problem` (by default the scenario's own) among the scenario's obstacles, in a world of
/// its own: the one way every caller — plan and run, figures, the benchmarks, Python — goes from
/// a scenario to a plan.
PlanResult planScenario(const Scenario& scenario, const PlannerSettings& settings,
                        const PlanCallbacks& callbacks = {});
PlanResult planScenario(const Scenario& scenario, const PlanningProblem& problem,
                        const PlannerSettings& settings, const PlanCallbacks& callbacks = {});

/// The solver's starting shape for a shape case: the Hermite guess for a pipe constraint, the
/// rest shape with the fixed masses moved otherwise.
Positions initialShape(const Lattice& lattice, const ShapeCase& shape);

}  // namespace defvol
