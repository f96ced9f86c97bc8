#pragma once
// Which OMPL planner searches our configuration space. Every one of them works through the same
// ConfigurationSpace, DeformationSampler (for those that take a valid-state sampler),
// ConfigurationValidityChecker and ContinuationMotionValidator: the physics decides every state
// and every edge whichever planner asks.
//
// - prm: the paper's PRM with our additions (workspace corridor, bridge test, deformation cache),
//   driven in rounds of milestones and enhancement nodes so that the roadmap is a function of
//   the seed (quasi_static_prm.h).
// - lazy_prm, rrt_connect, kpiece, biest, bit_star: OMPL's planners as they come, their own
//   random generators seeded from the run's seed. Tree planners extend by `range` (state-space
//   distance, about metres of mass motion) per step.
#include <ompl/base/OptimizationObjective.h>
#include <ompl/base/Planner.h>

#include <cstdint>
#include <optional>
#include <string>

#include "planning/configuration.h"

namespace defvol {

const char* toString(PlannerAlgorithm a);
/// The algorithm named s ("prm", "lazy_prm", "rrt_connect", "kpiece", "biest", "bit_star").
std::optional<PlannerAlgorithm> plannerAlgorithm(const std::string& s);
/// Every algorithm's name, for messages: "prm, lazy_prm, …".
std::string plannerAlgorithmNames();

/// The objective OMPL's planners are given: path length, the first solution good enough.
ompl::base::OptimizationObjectivePtr firstSolutionObjective(
    const ompl::base::SpaceInformationPtr& si);

/// One of OMPL's planners (not kPRM, which quasi_static_prm.h drives), its randomness seeded.
///   range  the largest state-space distance a tree planner extends by in one step
ompl::base::PlannerPtr makeOmplPlanner(PlannerAlgorithm a,
                                       const ompl::base::SpaceInformationPtr& si,
                                       std::uint32_t seed, double range);

}  // namespace defvol
