#include "planning/deformation_sampler.h"

#include <ompl/base/SpaceInformation.h>

#include <algorithm>

#include "planning/samplers/bridge_test.h"
#include "planning/samplers/end_shapes.h"

namespace defvol {

namespace ob = ompl::base;

DeformationSampler::DeformationSampler(const ob::SpaceInformation* si,
                                       const ConfigurationSpace& space, PlanningContext& ctx,
                                       SamplingCounts& counts, std::uint32_t seed,
                                       const CorridorGuide* guide)
    : ob::ValidStateSampler(si),
      space_(space),
      ctx_(ctx),
      counts_(counts),
      uniform_(si->allocStateSampler()) {
  // uniform_ comes from ConfigurationSpace's allocator, seeded per run; rng_ from the run too.
  name_ = "deformation";
  rng_.setLocalSeed(seed);
  const Positions& rest = ctx.lattice().rest();
  const Eigen::Array3d extent =
      rest.colwise().maxCoeff().transpose().array() - rest.colwise().minCoeff().transpose().array();
  wide_axis_ = extent.y() >= extent.z() ? Eigen::Vector3d::UnitY() : Eigen::Vector3d::UnitZ();
  if (guide && !guide->routes.empty())
    laying_.emplace(*guide, ctx, draws_, wide_axis_);
}

std::optional<PipeConstraint> DeformationSampler::drawConstraint(double r, ob::State* scratch) {
  const PlannerSettings& settings = ctx_.settings();
  const bool end_shapes = !space_.anchored() && settings.end_shape_fraction > 0.0;
  if (laying_ && r < settings.corridor_fraction) {
    laid_ = laying_->lay();
    if (!laid_)
      return std::nullopt;
    ++counts_.deformations_laid;
    ++counts_.deformations_sampled;
    kind_ = Kind::kLaid;
    return laid_->configuration.constraint;
  }
  if (end_shapes && r < settings.corridor_fraction + settings.end_shape_fraction) {
    kind_ = Kind::kEndShape;
    const Configuration& end = rng_.uniform01() < 0.5 ? ctx_.problem().start : ctx_.problem().goal;
    end_pose_ = end.pose;
    ++counts_.end_shapes_placed;
    return end.constraint;
  }
  kind_ = Kind::kUniform;
  if (space_.anchored() && settings.end_shape_fraction > 0.0 &&
      r < settings.corridor_fraction + settings.end_shape_fraction) {
    const std::optional<PipeConstraint> near = nearAnEnd(ctx_, draws_);
    if (near)
      ++counts_.deformations_sampled;
    return near;
  }
  uniform_->sampleUniform(scratch);
  ++counts_.deformations_sampled;
  return space_.configuration(scratch).constraint;
}

bool DeformationSampler::newDeformation() {
  // A few tries per call, so that PRM's termination condition is checked between them.
  ob::State* scratch = si_->allocState();
  const PlannerSettings& settings = ctx_.settings();
  bool found = false;
  for (int attempt = 0; attempt < 4 && !found; ++attempt) {
    laid_.reset();
    const std::optional<PipeConstraint> c = drawConstraint(rng_.uniform01(), scratch);
    if (!c)
      continue;
    const Deformation& d = ctx_.deformation(*c);
    if (!d.valid())
      continue;
    if (kind_ != Kind::kEndShape)
      ++counts_.deformations_valid;
    if (kind_ == Kind::kLaid)
      ++counts_.deformations_laid_valid;
    current_ = *c;
    current_shape_ = d.shape;
    ctx_.markNode(*c);
    // A laid deformation comes with its pose: a few placements near it (joined to each other
    // by rigid edges), not elsewhere, which would waste the corridor.
    const int n = space_.anchored() ? 1 : settings.nodes_per_deformation;
    placements_left_ = kind_ == Kind::kLaid ? std::min(n, settings.narrow_laying ? 3 : 1) : n;
    found = true;
  }
  si_->freeState(scratch);
  return found;
}

Eigen::Isometry3d DeformationSampler::uniformPose(ob::State* scratch) {
  uniform_->sampleUniform(scratch);
  return space_.configuration(scratch).pose;
}

std::optional<Eigen::Isometry3d> DeformationSampler::placement(ob::State* state) {
  if (space_.anchored())
    return *ctx_.problem().anchor;
  if (laid_) {
    // Close to where it was laid: the corridor fixed the pose together with the shape.
    const Eigen::Isometry3d pose =
        draws_.poseNear(laid_->configuration.pose, laid_->sigma, laid_->sigma_angle);
    if (!ctx_.problem().bounds.contains(Eigen::Vector3d(pose.translation())))
      return std::nullopt;
    return pose;
  }
  // An end shape's placement: straddling a narrow point (u < 1/2, with a route), slid along its
  // own axis (1/2 <= u < 3/4), else uniform or bridged like any other shape.
  const double u = kind_ == Kind::kEndShape ? rng_.uniform01() : 1.0;
  if (laying_ && u < 0.5)
    return straddlingNarrowPoint(*laying_, ctx_, draws_, current_, wide_axis_);
  if (u >= 0.5 && u < 0.75)
    return slidAlongOwnAxis(ctx_, draws_, current_, end_pose_);
  if (rng_.uniform01() >= ctx_.settings().bridge_fraction)
    return uniformPose(state);
  return bridgePlacement(ctx_, draws_, current_, current_shape_,
                         [&] { return uniformPose(state); });
}

bool DeformationSampler::sample(ob::State* state) {
  if (placements_left_ == 0 && !newDeformation())
    return false;
  --placements_left_;
  ++counts_.placements_tried;
  const std::optional<Eigen::Isometry3d> pose = placement(state);
  if (!pose)
    return false;
  Configuration cfg;
  cfg.constraint = current_;
  cfg.pose = *pose;
  space_.setState(cfg, state);
  const bool free = ctx_.collisionFree(current_shape_, cfg.pose);
  counts_.placements_free += free ? 1 : 0;
  counts_.placements_laid_free += free && laid_ ? 1 : 0;
  return free;
}

bool DeformationSampler::sampleNear(ob::State* state, const ob::State* near, double distance) {
  for (int attempt = 0; attempt < 4; ++attempt) {
    uniform_->sampleUniformNear(state, near, distance);
    if (si_->isValid(state))
      return true;
  }
  return false;
}

}  // namespace defvol
