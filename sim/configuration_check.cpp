#include "sim/configuration_check.h"

#include <limits>

namespace defvol {

std::vector<std::string> shapeProblems(const ShapeReport& shape, const ShapeLimits& limits) {
  std::vector<std::string> problems;
  if (shape.strain_max > limits.strain) {
    problems.push_back("its strain " + formatNumber(shape.strain_max) + " exceeds the limit " +
                       formatNumber(limits.strain));
  }
  if (shape.curvature_max > limits.curvature) {
    problems.push_back("its curvature " + formatNumber(shape.curvature_max) +
                       " 1/m exceeds the limit " + formatNumber(limits.curvature) + " 1/m");
  }
  if (shape.inverted_cells > 0)
    problems.push_back(std::to_string(shape.inverted_cells) + " of its cells are inverted");
  if (shape.self_intersecting)
    problems.push_back("its shape intersects itself");
  return problems;
}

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
  auto& problems = r.problems;
  // A saddle is reported below as instability, not twice.
  if (!r.solve.converged() && r.solve.status != SolveStatus::kUnstable) {
    problems.push_back(std::string("the minimization did not converge (") +
                       toString(r.solve.status) + ")");
  }
  if (r.solve.status == SolveStatus::kInvalidStart) {
    r.clearance = std::numeric_limits<double>::quiet_NaN();
    return r;
  }
  r.equilibrium = checkEquilibrium(lattice, fixed, r.solve.positions, limits, true);
  const EquilibriumReport& eq = r.equilibrium;
  for (std::string& p : shapeProblems(eq.shape, limits))
    problems.push_back(std::move(p));
  if (!eq.stable) {
    problems.push_back("not a stable equilibrium (smallest eigenvalue " +
                       formatNumber(eq.min_eigenvalue) + " N/m)");
  }
  if (world != nullptr && world->obstacleCount() > 0) {
    world->updateLattice(r.solve.positions, pose);
    r.in_collision = world->inCollision(margin);
    r.clearance = world->clearance(std::max(clearance_cap, margin));
    if (r.in_collision)
      problems.push_back(collisionProblem(r.clearance, margin));
  } else {
    r.clearance = std::numeric_limits<double>::infinity();
  }
  r.valid = problems.empty();
  return r;
}

}  // namespace defvol
