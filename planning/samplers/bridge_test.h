#pragma once
// Sampling strategy: placements by the bridge test (bridge_fraction of a free object's
// placements). Two colliding placements near each other whose midpoint is free lie across a
// narrow passage. Open space (both ends free) and flat walls (the midpoint collides too) mostly
// fail it, so these samples gather where uniform ones are rare.
#include <functional>
#include <optional>

#include "planning/planning_context.h"
#include "planning/samplers/sampling_draws.h"

namespace defvol {

/// The midpoint of a bridge for the shape (#N by 3, face A's frame) of `constraint`: the first
/// end from uniform_pose(), the second near it; nullopt when either end is free or the
/// midpoint is outside the bounds. (The caller checks the midpoint's collision.)
std::optional<Eigen::Isometry3d> bridgePlacement(
    PlanningContext& ctx, SamplingDraws& draws, const PipeConstraint& constraint,
    const Positions& shape, const std::function<Eigen::Isometry3d()>& uniform_pose);

}  // namespace defvol
