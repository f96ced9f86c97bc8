#pragma once
// Shortcut smoothing of a path of waypoints, our counterpart of OMPL's PathSimplifier: it must
// keep every edge a motion the continuation validator accepts, so it only ever replaces a stretch
// by one validated motion, and never one that reaches a higher energy.
#include <ompl/base/SpaceInformation.h>

#include <functional>
#include <vector>

#include "planning/configuration_space.h"
#include "planning/continuation_motion_validator.h"

namespace defvol {

class PathSmoother {
 public:
  PathSmoother(const ompl::base::SpaceInformationPtr& si, const ConfigurationSpace& space,
               const ContinuationMotionValidator& validator)
      : si_(si), space_(space), validator_(validator) {}

  struct Measure {
    double length = 0.0;      ///< state-space distance travelled
    double max_energy = 0.0;  ///< [J]
  };
  /// Length and largest energy of the stretch of edges from waypoint `from` to `to`.
  Measure measure(const std::vector<ompl::base::State*>& states, size_t from, size_t to) const;

  /// Greedy shortcuts, farthest first, at most three tries per waypoint: a fixed budget, so the
  /// result does not depend on the machine's speed. A shortcut must be a valid motion, shorter,
  /// and reach no higher energy than the stretch it replaces. Freed states are released.
  void shortcut(std::vector<ompl::base::State*>& states, const std::function<bool()>& stop) const;

 private:
  const MotionRecord* record(const ompl::base::State* a, const ompl::base::State* b) const;
  ompl::base::SpaceInformationPtr si_;
  const ConfigurationSpace& space_;
  const ContinuationMotionValidator& validator_;
};

}  // namespace defvol
