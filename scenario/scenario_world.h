#pragma once
// From a loaded scenario to the objects the libraries work on.
#include "geometry/collision_world.h"
#include "scenario/scenario.h"

namespace defvol {

/// Adds every obstacle of the scenario to the world, in file order.
void addObstacles(const Scenario& scenario, CollisionWorld& world);

/// The solver's starting shape for a shape case: the Hermite guess for a pipe constraint, the
/// rest shape with the fixed masses moved otherwise.
Positions initialShape(const Lattice& lattice, const ShapeCase& shape);

}  // namespace defvol
