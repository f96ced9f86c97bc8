#include "solve/configuration_check.h"

#include <limits>

namespace defvol {

std::string collisionProblem(double clearance, double margin) {
  return clearance < 0.0
             ? "it overlaps an obstacle by " + formatNumber(-clearance) + " m"
             : "it is " + formatNumber(clearance) + " m from an obstacle, nearer than the margin " +
                   formatNumber(margin) + " m";
}

ConfigurationReport checkConfiguration(ShapeSolver& solver, const FixedMasses& fixed,
                                       const Positions& start, const Eigen::Isometry3d& pose,
                                       CollisionWorld* world, const ShapeLimits& limits,
                                       double margin, double clearance_cap) {
  const Lattice& lattice = solver.lattice();
  ConfigurationReport r;
  r.solve = solver.solve(fixed, start);
  if (r.solve.status == SolveStatus::kInvalidStart) {
    r.verdict = judgeShape(r.solve.status, nullptr, limits);
    r.clearance = std::numeric_limits<double>::quiet_NaN();
    return r;
  }
  r.equilibrium = checkEquilibrium(lattice, fixed, r.solve.positions, limits, true);
  const EquilibriumReport& eq = r.equilibrium;
  r.verdict =
      judgeShape(r.solve.status, &eq.shape, limits, StabilityCheck{eq.stable, eq.min_eigenvalue});
  if (world != nullptr && world->obstacleCount() > 0) {
    CollisionWorld::Placed placed = world->at(r.solve.positions, pose);
    r.in_collision = placed.inCollision(margin);
    r.clearance = placed.clearance(std::max(clearance_cap, margin));
    r.clearance_by_obstacle = placed.clearances(std::max(clearance_cap, margin));
    if (r.in_collision)
      r.verdict.add(Fault::kCollision, collisionProblem(r.clearance, margin));
  } else {
    r.clearance = std::numeric_limits<double>::infinity();
  }
  return r;
}

}  // namespace defvol
