#pragma once
// OMPL's MotionValidator over PlanningContext: the continuation local planner (local_planner.h).
// check() returns the record of every motion it accepts (its steps), so the path can be
// recomputed exactly, and registers the shapes of the states it ends on as node shapes; OMPL's
// checkMotion, which can only answer yes or no, hands the check to the plan's MotionRecords.
#include <ompl/base/MotionValidator.h>

#include "planning/configuration_space.h"
#include "planning/local_planner.h"
#include "planning/motion_records.h"

namespace defvol {

class ContinuationMotionValidator : public ompl::base::MotionValidator {
 public:
  ///   store  where checkMotion keeps the records of accepted motions (outlives the validator)
  ContinuationMotionValidator(const ompl::base::SpaceInformationPtr& si,
                              const ConfigurationSpace& space, PlanningContext& ctx,
                              MotionRecords& store);
  /// A motion rejected for good before is answered from the store (MotionRecords::rejection).
  bool checkMotion(const ompl::base::State* s1, const ompl::base::State* s2) const override;
  bool checkMotion(const ompl::base::State* s1, const ompl::base::State* s2,
                   std::pair<ompl::base::State*, double>& last_valid) const override;

  /// The motion from s1 to s2 checked by continuation, with its verdict and the records it made
  /// (nothing kept, nothing counted: keep() does both).
  ///   last_valid  as OMPL's checkMotion: set to the last valid state and its fraction, or null
  MotionCheck check(const ompl::base::State* s1, const ompl::base::State* s2,
                    std::pair<ompl::base::State*, double>* last_valid) const;
  /// Keeps a check in the store (MotionRecords::keep: its records, and its count among the
  /// edges); returns c.valid. checkMotion keeps every check; a speculative worker's check is
  /// kept when it commits.
  bool keep(MotionCheck c) const;
  /// The records kept.
  const MotionRecords& records() const { return store_; }
  /// The key of the motion from s1 to s2 in a MotionRecords.
  MotionKey key(const ompl::base::State* s1, const ompl::base::State* s2) const;

 private:
  const ConfigurationSpace& space_;
  PlanningContext& ctx_;
  MotionRecords& store_;
};

}  // namespace defvol
