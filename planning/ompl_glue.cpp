#include "planning/ompl_glue.h"

#include <ompl/base/SpaceInformation.h>

#include <cmath>

namespace defvol {

namespace ob = ompl::base;

// ---- sampling ---------------------------------------------------------------------------------

DeformationSampler::DeformationSampler(const ob::SpaceInformation* si,
                                       const ConfigurationSpace& space, PlanningContext& ctx,
                                       std::uint32_t seed, const CorridorGuide* guide)
    : ob::ValidStateSampler(si),
      space_(space),
      ctx_(ctx),
      uniform_(si->allocStateSampler()),
      guide_(guide) {
  // uniform_ comes from ConfigurationSpace's allocator, seeded per run; rng_ from the run too.
  name_ = "deformation";
  rng_.setLocalSeed(seed);
}

bool DeformationSampler::newDeformation() {
  // A few tries per call, so that PRM's termination condition is checked between them.
  ob::State* scratch = si_->allocState();
  bool found = false;
  for (int attempt = 0; attempt < 4 && !found; ++attempt) {
    laid_pose_.reset();
    PipeConstraint c;
    if (guide_ && rng_.uniform01() < ctx_.settings().corridor_fraction) {
      const std::optional<Configuration> laid = alongCorridor();
      if (!laid)
        continue;
      c = laid->constraint;
      laid_pose_ = laid->pose;
      ++ctx_.stats.deformations_laid;
    } else {
      uniform_->sampleUniform(scratch);
      c = space_.configuration(scratch).constraint;
    }
    ++ctx_.stats.deformations_sampled;
    const Deformation& d = ctx_.deformation(c);
    if (d.valid()) {
      ++ctx_.stats.deformations_valid;
      current_ = c;
      current_shape_ = d.shape;
      ctx_.markNode(c);
      // A laid deformation comes with its pose: placing it elsewhere would waste the corridor.
      placements_left_ =
          space_.anchored() || laid_pose_ ? 1 : ctx_.settings().nodes_per_deformation;
      if (laid_pose_)
        ++ctx_.stats.deformations_laid_valid;
      found = true;
    }
  }
  si_->freeState(scratch);
  return found;
}

std::optional<Configuration> DeformationSampler::alongCorridor() {
  // Where the pipe lies and which way round; then each end is moved and turned a little, so
  // the samples cover the corridor's section and not only its centre line (a pipe rounding a
  // corner has its ends towards the outer walls).
  const Corridor& corridor = guide_->corridor;
  const double length = ctx_.lattice().length();
  const double s = rng_.uniformReal(0.0, corridor.length());
  const bool forward = guide_->direction > 0 || (guide_->direction == 0 && rng_.uniform01() < 0.5);
  PipeEnds ends = layAlong(corridor, s, length, forward);
  const double sigma = 0.05 * length, sigma_angle = 10.0 * M_PI / 180.0;
  const auto turn = [&](const Eigen::Vector3d& v) {
    Eigen::Vector3d axis(rng_.gaussian01(), rng_.gaussian01(), rng_.gaussian01());
    if (axis.norm() < 1e-12)
      return v;
    return Eigen::Vector3d(Eigen::AngleAxisd(rng_.gaussian(0.0, sigma_angle), axis.normalized()) *
                           v);
  };
  for (int a = 0; a < 3; ++a) {
    ends.a[a] += rng_.gaussian(0.0, sigma);
    ends.b[a] += rng_.gaussian(0.0, sigma);
  }
  ends.axis_a = turn(ends.axis_a);
  ends.axis_b = turn(ends.axis_b);
  const Configuration cfg = configurationOf(ends, rng_.uniformReal(-M_PI, M_PI));
  const Bounds& bounds = ctx_.problem().bounds;
  if (!bounds.contains(cfg.constraint) || !bounds.contains(Eigen::Vector3d(cfg.pose.translation())))
    return std::nullopt;
  return cfg;
}

Eigen::Isometry3d DeformationSampler::uniformPose(ob::State* scratch) {
  uniform_->sampleUniform(scratch);
  return space_.configuration(scratch).pose;
}

Eigen::Isometry3d DeformationSampler::poseNear(const Eigen::Isometry3d& pose, double sigma,
                                               double sigma_angle) {
  Eigen::Isometry3d out = pose;
  for (int a = 0; a < 3; ++a)
    out.translation()[a] += rng_.gaussian(0.0, sigma);
  Eigen::Vector3d axis(rng_.gaussian01(), rng_.gaussian01(), rng_.gaussian01());
  if (axis.norm() < 1e-12)
    axis = Eigen::Vector3d::UnitZ();
  out.linear() =
      Eigen::AngleAxisd(rng_.gaussian(0.0, sigma_angle), axis.normalized()) * pose.linear();
  return out;
}

bool DeformationSampler::sample(ob::State* state) {
  if (placements_left_ == 0 && !newDeformation())
    return false;
  --placements_left_;
  Configuration cfg;
  cfg.constraint = current_;
  ++ctx_.stats.placements_tried;
  if (space_.anchored()) {
    cfg.pose = *ctx_.problem().anchor;
  } else if (laid_pose_) {
    // Close to where it was laid: the corridor fixed the pose together with the shape.
    cfg.pose = poseNear(*laid_pose_, 0.02 * ctx_.lattice().length(), 3.0 * M_PI / 180.0);
    if (!ctx_.problem().bounds.contains(Eigen::Vector3d(cfg.pose.translation())))
      return false;
  } else if (rng_.uniform01() >= ctx_.settings().bridge_fraction) {
    cfg.pose = uniformPose(state);
  } else {
    // The bridge test: two colliding placements near each other whose midpoint is free lie
    // across a narrow passage. Open space (both ends free) and flat walls (the midpoint
    // collides too) mostly fail it, so these samples gather where uniform ones are rare.
    const Eigen::Isometry3d p1 = uniformPose(state);
    if (ctx_.collisionFree(current_shape_, p1))
      return false;
    // σ of a quarter of the pipe's length and 15°: wide enough for the two ends of a bridge to
    // land on opposite walls of a passage about as wide as the pipe is long over four.
    const Eigen::Isometry3d p2 = poseNear(p1, 0.25 * ctx_.lattice().length(), 15.0 * M_PI / 180.0);
    if (ctx_.collisionFree(current_shape_, p2))
      return false;
    Configuration c1, c2;
    c1.constraint = c2.constraint = current_;
    c1.pose = p1;
    c2.pose = p2;
    cfg.pose = interpolate(c1, c2, 0.5).pose;
    if (!ctx_.problem().bounds.contains(Eigen::Vector3d(cfg.pose.translation())))
      return false;
  }
  space_.setState(cfg, state);
  const bool free = ctx_.collisionFree(current_shape_, cfg.pose);
  ctx_.stats.placements_free += free ? 1 : 0;
  ctx_.stats.placements_laid_free += free && laid_pose_ ? 1 : 0;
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

// ---- validity ---------------------------------------------------------------------------------

ConfigurationValidityChecker::ConfigurationValidityChecker(const ob::SpaceInformationPtr& si,
                                                           const ConfigurationSpace& space,
                                                           PlanningContext& ctx)
    : ob::StateValidityChecker(si), space_(space), ctx_(ctx) {}

bool ConfigurationValidityChecker::isValid(const ob::State* state) const {
  const Configuration cfg = space_.configuration(state);
  const Deformation& d = ctx_.deformation(cfg.constraint);
  return d.valid() && ctx_.collisionFree(d.shape, cfg.pose);
}

// ---- motions ----------------------------------------------------------------------------------

ContinuationMotionValidator::ContinuationMotionValidator(const ob::SpaceInformationPtr& si,
                                                         const ConfigurationSpace& space,
                                                         PlanningContext& ctx)
    : ob::MotionValidator(si), space_(space), ctx_(ctx) {}

bool ContinuationMotionValidator::checkMotion(const ob::State* s1, const ob::State* s2) const {
  return check(s1, s2, nullptr);
}

bool ContinuationMotionValidator::checkMotion(const ob::State* s1, const ob::State* s2,
                                              std::pair<ob::State*, double>& last_valid) const {
  return check(s1, s2, &last_valid);
}

bool ContinuationMotionValidator::check(const ob::State* s1, const ob::State* s2,
                                        std::pair<ob::State*, double>* last_valid) const {
  const Configuration a = space_.configuration(s1);
  const Configuration b = space_.configuration(s2);
  // Copies: with the cache off, a second lookup would overwrite the first.
  const Deformation from = ctx_.deformation(a.constraint);
  ++ctx_.stats.edges_tried;
  if (!from.valid()) {  // only for states that were never nodes
    ++ctx_.stats.edges_rejected[static_cast<int>(from.verdict)];
    ++invalid_;
    return false;
  }
  const bool b_is_node = ctx_.known(b.constraint);
  Positions end_shape;
  if (b_is_node)
    end_shape = ctx_.deformation(b.constraint).shape;
  const LocalPlan plan = planLocally(ctx_, a, from, b, b_is_node ? &end_shape : nullptr);

  const std::vector<double> ka = space_.key(s1), kb = space_.key(s2);
  if (plan.valid()) {
    ++ctx_.stats.edges_valid;
    ++valid_;
    if (!b_is_node)
      ctx_.remember(b.constraint, plan.last);
    records_[{ka, kb}] = {b, plan.steps, si_->distance(s1, s2), plan.max_energy};
    return true;
  }
  ++ctx_.stats.edges_rejected[static_cast<int>(plan.rejection)];
  ++invalid_;
  if (last_valid) {
    // OMPL wants the last valid state along the motion; it becomes a node (random bounce), so
    // its shape is remembered and its motion recorded like any accepted one.
    const Configuration reached = interpolate(a, b, plan.reached);
    if (last_valid->first && plan.reached > 0.0) {
      space_.setState(reached, last_valid->first);
      ctx_.remember(reached.constraint, plan.last);
      records_[{ka, space_.key(last_valid->first)}] = {
          b, plan.steps, si_->distance(s1, last_valid->first), plan.max_energy};
    }
    last_valid->second = plan.reached;
  }
  return false;
}

const MotionRecord* ContinuationMotionValidator::record(const std::vector<double>& a,
                                                        const std::vector<double>& b) const {
  const auto it = records_.find({a, b});
  return it == records_.end() ? nullptr : &it->second;
}

}  // namespace defvol
