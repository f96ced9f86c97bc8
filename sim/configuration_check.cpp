#include "sim/configuration_check.h"

#include <limits>

namespace defvol {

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
  if (eq.shape.strain_max > limits.strain) {
    problems.push_back("strain " + formatNumber(eq.shape.strain_max) + " exceeds the limit " +
                       formatNumber(limits.strain));
  }
  if (eq.shape.curvature_max > limits.curvature) {
    problems.push_back("curvature " + formatNumber(eq.shape.curvature_max) +
                       " 1/m exceeds the limit " + formatNumber(limits.curvature) + " 1/m");
  }
  if (eq.shape.inverted_cells > 0)
    problems.push_back(std::to_string(eq.shape.inverted_cells) + " inverted cells");
  if (eq.shape.self_intersecting)
    problems.push_back("the shape intersects itself");
  if (!eq.stable) {
    problems.push_back("not a stable equilibrium (smallest eigenvalue " +
                       formatNumber(eq.min_eigenvalue) + " N/m)");
  }
  if (world != nullptr && world->obstacleCount() > 0) {
    world->updateLattice(r.solve.positions, pose);
    r.in_collision = world->inCollision(margin);
    r.clearance = world->clearance(std::max(clearance_cap, margin));
    if (r.in_collision) {
      problems.push_back(r.clearance < 0.0
                             ? "it overlaps an obstacle by " + formatNumber(-r.clearance) + " m"
                             : "it is " + formatNumber(r.clearance) +
                                   " m from an obstacle, nearer than the margin " +
                                   formatNumber(margin) + " m");
    }
  } else {
    r.clearance = std::numeric_limits<double>::infinity();
  }
  r.valid = problems.empty();
  return r;
}

}  // namespace defvol
