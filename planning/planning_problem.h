#pragma once
// A planning query: the object, its limits and margin, face A's anchor if any, the start, the
// goal and where the planner may sample. The obstacles are not here: they live in the
// CollisionWorld that plan() is given beside it.
#include <Eigen/Geometry>
#include <optional>
#include <vector>

#include "body/lattice.h"
#include "planning/configuration.h"
#include "solve/shape_checks.h"

namespace defvol {

struct PlanningProblem {
  LatticeSettings object;
  ShapeLimits limits;
  double clearance = 0.0;                   ///< the smallest allowed distance to an obstacle [m]
  std::optional<Eigen::Isometry3d> anchor;  ///< face A fixed in the world (5-D planning)
  Configuration start, goal;
  Bounds bounds;
  /// Per obstacle: is it the base an anchored face A rests against? Its clearance is fixed by
  /// the anchor, not by the path, so the path's clearance leaves it out (plan() fills it in).
  std::vector<bool> anchor_base;

  bool anchored() const { return anchor.has_value(); }
};

}  // namespace defvol
