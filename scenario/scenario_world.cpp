#include "scenario/scenario_world.h"

#include "body/initial_guess.h"

namespace defvol {

void addObstacles(const Scenario& scenario, CollisionWorld& world) {
  for (const Obstacle& o : scenario.obstacles) {
    switch (o.kind) {
      case Obstacle::Kind::kMesh:
        world.addMesh(o.mesh, o.pose, o.scale);
        break;
      case Obstacle::Kind::kBox:
        world.addBox(0.5 * o.size, o.pose);
        break;
      case Obstacle::Kind::kSphere:
        world.addSphere(o.radius, o.pose);
        break;
      case Obstacle::Kind::kCylinder:
        world.addCylinder(o.radius, 0.5 * o.height, o.pose);
        break;
    }
  }
}

Positions initialShape(const Lattice& lattice, const ShapeCase& shape) {
  return shape.pipe ? hermiteGuess(lattice, *shape.pipe) : restGuess(lattice, shape.fixed);
}

PlanResult planScenario(const Scenario& scenario, const PlannerSettings& settings,
                        const PlanCallbacks& callbacks) {
  return planScenario(scenario, scenario.problem, settings, callbacks);
}

PlanResult planScenario(const Scenario& scenario, const PlanningProblem& problem,
                        const PlannerSettings& settings, const PlanCallbacks& callbacks) {
  CollisionWorld world;
  addObstacles(scenario, world);
  return plan(problem, world, settings, callbacks);
}

}  // namespace defvol
