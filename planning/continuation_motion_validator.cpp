#include "planning/continuation_motion_validator.h"

#include <ompl/base/SpaceInformation.h>

namespace defvol {

namespace ob = ompl::base;

ContinuationMotionValidator::ContinuationMotionValidator(const ob::SpaceInformationPtr& si,
                                                         const ConfigurationSpace& space,
                                                         PlanningContext& ctx, MotionRecords& store)
    : ob::MotionValidator(si), space_(space), ctx_(ctx), store_(store) {}

bool ContinuationMotionValidator::checkMotion(const ob::State* s1, const ob::State* s2) const {
  if (store_.rejection(key(s1, s2))) {
    store_.keepCached();
    return false;
  }
  return keep(check(s1, s2, nullptr));
}

MotionKey ContinuationMotionValidator::key(const ob::State* s1, const ob::State* s2) const {
  return {space_.key(s1), space_.key(s2)};
}

bool ContinuationMotionValidator::checkMotion(const ob::State* s1, const ob::State* s2,
                                              std::pair<ob::State*, double>& last_valid) const {
  return keep(check(s1, s2, &last_valid));
}

bool ContinuationMotionValidator::keep(MotionCheck c) const {
  ++(c.valid ? valid_ : invalid_);  // OMPL's own counts
  return store_.keep(std::move(c));
}

MotionCheck ContinuationMotionValidator::check(const ob::State* s1, const ob::State* s2,
                                               std::pair<ob::State*, double>* last_valid) const {
  MotionCheck out;
  out.key = key(s1, s2);
  const Configuration a = space_.configuration(s1);
  const Configuration b = space_.configuration(s2);
  // Copies: with the cache off, a second lookup would overwrite the first.
  const Deformation from = ctx_.deformation(a.constraint);
  if (!from.valid()) {  // only for states that were never nodes
    out.fault = from.verdict;
    return out;
  }
  const bool b_is_node = ctx_.known(b.constraint);
  out.repeatable = b_is_node;
  Positions end_shape;
  if (b_is_node)
    end_shape = ctx_.deformation(b.constraint).shape;
  const LocalPlan plan = planLocally(ctx_, a, from, b, b_is_node ? &end_shape : nullptr);

  const std::vector<double>& ka = out.key.first;
  const std::vector<double>& kb = out.key.second;
  out.steps = static_cast<long>(plan.steps.size());
  out.fault = plan.rejection;
  if (plan.valid()) {
    if (!b_is_node)
      ctx_.remember(b.constraint, plan.last);
    out.records.push_back({{ka, kb}, {b, plan.steps, si_->distance(s1, s2), plan.max_energy}});
    out.valid = true;
    return out;
  }
  if (last_valid) {
    // OMPL wants the last valid state along the motion; it becomes a node (random bounce), so
    // its shape is remembered and its motion recorded like any accepted one.
    const Configuration reached =
        interpolate(a, b, plan.reached, ctx_.problem().bounds.circularTheta());
    if (last_valid->first && plan.reached > 0.0) {
      space_.setState(reached, last_valid->first);
      // A rigid motion reaches its own node's shape, which may be a remembered one another
      // thread is reading (a passage's fitted state): it is not written again.
      if (!ctx_.known(reached.constraint))
        ctx_.remember(reached.constraint, plan.last);
      out.records.push_back(
          {{ka, space_.key(last_valid->first)},
           {b, plan.steps, si_->distance(s1, last_valid->first), plan.max_energy}});
    }
    last_valid->second = plan.reached;
  }
  return out;
}

}  // namespace defvol
