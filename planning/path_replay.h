#pragma once
// The dense path from the accepted motions between waypoints: each edge's states recomputed
// from the motion validator's record, then joined into one sequence of states.
#include <ompl/base/State.h>

#include <vector>

#include "planning/configuration_space.h"
#include "planning/continuation_motion_validator.h"
#include "planning/local_planner.h"

namespace defvol {

/// Appends an edge's replayed states to a dense path. The first state of a segment repeats the
/// last one already on the path when both are the same waypoint in the same shape at the same
/// place; it is dropped then, and only then: a state with the same shape elsewhere (a rigid move
/// between two placements of one deformation) is a step of the path.
void appendSegment(std::vector<PathState>& path, std::vector<PathState> segment);

/// The states of the accepted motion between two consecutive waypoints, recomputed from its
/// record (checked in either direction), from s1 to s2.
std::vector<PathState> replayEdge(PlanningContext& ctx, const ConfigurationSpace& space,
                                  const ContinuationMotionValidator& validator,
                                  const ompl::base::State* s1, const ompl::base::State* s2);

/// How many states replaying the edge from s1 to s2 adds: its accepted steps.
std::size_t replayedSteps(const ConfigurationSpace& space,
                          const ContinuationMotionValidator& validator, const ompl::base::State* s1,
                          const ompl::base::State* s2);

}  // namespace defvol
