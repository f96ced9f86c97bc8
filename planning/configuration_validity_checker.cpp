#include "planning/configuration_validity_checker.h"

namespace defvol {

namespace ob = ompl::base;

ConfigurationValidityChecker::ConfigurationValidityChecker(const ob::SpaceInformationPtr& si,
                                                           const ConfigurationSpace& space,
                                                           PlanningContext& ctx)
    : ob::StateValidityChecker(si), space_(space), ctx_(ctx) {}

bool ConfigurationValidityChecker::isValid(const ob::State* state) const {
  const Configuration cfg = space_.configuration(state);
  const Deformation& d = ctx_.deformation(cfg.constraint);
  return d.valid() && ctx_.collisionFree(d.shape, cfg.pose);
}

}  // namespace defvol
