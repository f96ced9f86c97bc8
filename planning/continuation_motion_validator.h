#pragma once
// OMPL's MotionValidator over PlanningContext: the continuation local planner (local_planner.h).
// It records every motion it accepts (its steps), so the path can be recomputed exactly, and
// registers the shapes of the states it ends on as node shapes.
#include <ompl/base/MotionValidator.h>

#include <map>
#include <utility>
#include <vector>

#include "planning/configuration_space.h"
#include "planning/local_planner.h"

namespace defvol {

/// What is kept of an accepted motion: enough to recompute it.
struct MotionRecord {
  Configuration to;           ///< the configuration planned towards (beyond the end when cut short)
  std::vector<double> steps;  ///< accepted interpolation parameters
  double length = 0.0;        ///< state-space distance actually travelled
  double max_energy = 0.0;
};

class ContinuationMotionValidator : public ompl::base::MotionValidator {
 public:
  ContinuationMotionValidator(const ompl::base::SpaceInformationPtr& si,
                              const ConfigurationSpace& space, PlanningContext& ctx);
  bool checkMotion(const ompl::base::State* s1, const ompl::base::State* s2) const override;
  bool checkMotion(const ompl::base::State* s1, const ompl::base::State* s2,
                   std::pair<ompl::base::State*, double>& last_valid) const override;

  /// The record of the motion from a to b as accepted (forward), or nullptr.
  const MotionRecord* record(const std::vector<double>& a, const std::vector<double>& b) const;
  /// Takes the record of the accepted motion from s1 to s2 out of this validator (a worker's),
  /// for addRecord on the planner's, so that the path can be recomputed from that one alone.
  MotionRecord takeRecord(const ompl::base::State* s1, const ompl::base::State* s2);
  void addRecord(const ompl::base::State* s1, const ompl::base::State* s2, MotionRecord r);

 private:
  bool check(const ompl::base::State* s1, const ompl::base::State* s2,
             std::pair<ompl::base::State*, double>* last_valid) const;
  const ConfigurationSpace& space_;
  PlanningContext& ctx_;
  mutable std::map<std::pair<std::vector<double>, std::vector<double>>, MotionRecord> records_;
};

}  // namespace defvol
