#pragma once
// Is a configuration (a constraint and a pose) one the object may be in? Minimizes its shape,
// checks the equilibrium (limits, inversion, self-intersection, stability) and places the shape
// among the obstacles. The shape's verdict (verdict.h) and the placement's come with their
// reasons, worded for a report.
#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "geometry/collision_world.h"
#include "solve/equilibrium_check.h"
#include "solve/shape_solver.h"
#include "solve/verdict.h"

namespace defvol {

struct ConfigurationReport {
  SolveResult solve;
  EquilibriumReport equilibrium;
  bool in_collision = false;
  /// Smallest distance to an obstacle [m] (negative: penetration), at most the cap asked for;
  /// +inf without obstacles.
  double clearance = 0.0;
  /// The same per obstacle, in the order they were added (empty without obstacles or a shape).
  std::vector<double> clearance_by_obstacle;
  /// The shape's verdict, with kCollision when the placement is too near (reasons worded for a
  /// report, one phrase each).
  Verdict verdict;
  bool valid() const { return verdict.valid(); }
};

/// Why a placement with this clearance [m] is too near: overlapping, or nearer than the margin.
std::string collisionProblem(double clearance, double margin);

/// Minimizes `fixed` from `start` with `solver`, checks the shape, and places it at `pose`.
///   fixed     a validated constraint for the solver's lattice
///   start     #N by 3 initial shape (the Hermite guess for a pipe constraint)
///   pose      face A's frame in the world
///   world     with the solver's lattice set (CollisionWorld::setBody), or nullptr when
///             there are no obstacles
///   margin    the smallest allowed clearance [m]
///   clearance_cap  the largest clearance worth measuring [m] (the query grows with it)
ConfigurationReport checkConfiguration(ShapeSolver& solver, const FixedMasses& fixed,
                                       const Positions& start, const Eigen::Isometry3d& pose,
                                       CollisionWorld* world, const ShapeLimits& limits,
                                       double margin, double clearance_cap);

}  // namespace defvol
