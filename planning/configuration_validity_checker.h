#pragma once
// OMPL's StateValidityChecker over PlanningContext, thinly: a configuration is valid when its node
// shape (minimized once, cached) is a valid equilibrium and, placed at its pose, clear of the
// obstacles by the margin.
#include <ompl/base/StateValidityChecker.h>

#include "planning/configuration_space.h"
#include "planning/planning_context.h"

namespace defvol {

class ConfigurationValidityChecker : public ompl::base::StateValidityChecker {
 public:
  ConfigurationValidityChecker(const ompl::base::SpaceInformationPtr& si,
                               const ConfigurationSpace& space, PlanningContext& ctx);
  bool isValid(const ompl::base::State* state) const override;

 private:
  const ConfigurationSpace& space_;
  PlanningContext& ctx_;
};

}  // namespace defvol
