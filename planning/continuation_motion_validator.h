#pragma once
// OMPL's MotionValidator over PlanningContext: the continuation local planner (local_planner.h).
// check() returns the record of every motion it accepts (its steps), so the path can be
// recomputed exactly, and registers the shapes of the states it ends on as node shapes; OMPL's
// checkMotion, which can only answer yes or no, hands the records to the plan's MotionRecords.
#include <ompl/base/MotionValidator.h>

#include <utility>
#include <vector>

#include "planning/configuration_space.h"
#include "planning/local_planner.h"
#include "planning/motion_records.h"

namespace defvol {

/// What checking one motion found, and the records of what it accepted: the motion, or the
/// stretch up to the last valid state OMPL asked for. The caller keeps the records.
struct MotionCheck {
  bool valid = false;
  Fault fault = Fault::kNone;  ///< why not valid
  long steps = 0;              ///< continuation steps accepted along it
  std::vector<std::pair<MotionKey, MotionRecord>> records;
};

class ContinuationMotionValidator : public ompl::base::MotionValidator {
 public:
  ///   store  where checkMotion keeps the records of accepted motions (outlives the validator)
  ContinuationMotionValidator(const ompl::base::SpaceInformationPtr& si,
                              const ConfigurationSpace& space, PlanningContext& ctx,
                              MotionRecords& store);
  bool checkMotion(const ompl::base::State* s1, const ompl::base::State* s2) const override;
  bool checkMotion(const ompl::base::State* s1, const ompl::base::State* s2,
                   std::pair<ompl::base::State*, double>& last_valid) const override;

  /// The motion from s1 to s2 checked by continuation, with its verdict and the records it made
  /// (nothing kept, nothing counted: keep() does both).
  ///   last_valid  as OMPL's checkMotion: set to the last valid state and its fraction, or null
  MotionCheck check(const ompl::base::State* s1, const ompl::base::State* s2,
                    std::pair<ompl::base::State*, double>* last_valid) const;
  /// Counts a check in the plan's statistics (the edge counts are the checks kept, so that a
  /// plan's counts do not depend on its threads) and keeps its records; returns c.valid.
  /// checkMotion keeps every check; a speculative worker's check is kept when it commits.
  bool keep(MotionCheck c) const;
  /// The records kept.
  const MotionRecords& records() const { return store_; }

 private:
  const ConfigurationSpace& space_;
  PlanningContext& ctx_;
  MotionRecords& store_;
};

}  // namespace defvol
