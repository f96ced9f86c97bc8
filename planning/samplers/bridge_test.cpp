#include "planning/samplers/bridge_test.h"

#include "core/units.h"

namespace defvol {

std::optional<Eigen::Isometry3d> bridgePlacement(
    PlanningContext& ctx, SamplingDraws& draws, const PipeConstraint& constraint,
    const Positions& shape, const std::function<Eigen::Isometry3d()>& uniform_pose) {
  const Eigen::Isometry3d p1 = uniform_pose();
  if (ctx.collisionFree(shape, p1))
    return std::nullopt;
  // σ of a quarter of the pipe's length and 15°: wide enough for the two ends of a bridge to
  // land on opposite walls of a passage about as wide as the pipe is long over four.
  const Eigen::Isometry3d p2 = draws.poseNear(p1, 0.25 * ctx.lattice().length(), 15.0 * kDegree);
  if (ctx.collisionFree(shape, p2))
    return std::nullopt;
  Configuration c1, c2;
  c1.constraint = c2.constraint = constraint;
  c1.pose = p1;
  c2.pose = p2;
  const Eigen::Isometry3d mid = interpolate(c1, c2, 0.5, false).pose;
  if (!ctx.problem().bounds.contains(Eigen::Vector3d(mid.translation())))
    return std::nullopt;
  return mid;
}

}  // namespace defvol
