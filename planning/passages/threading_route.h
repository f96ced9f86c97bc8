#pragma once
// Where an anchored object's face B must go. Face A is held, so the cable sweeps a surface
// whose other edges are its start shape, its goal shape and face B's track: B's track can be
// deformed into the way back along the start's centre line to face A and out along the goal's,
// without crossing an obstacle. That way, pulled taut (taut_way.h), is the route: it goes over
// and under what the goal's shape goes over and under (a cable woven through a rack), where the
// shortest way from B's start to its goal need not (threading_sampler.h follows it).
#include <optional>

#include "planning/corridor/corridor.h"
#include "planning/planning_context.h"

namespace defvol {

struct ThreadingRoute {
  Corridor way;       ///< face B's centre, start to goal [world], with the clearance at its points
  double open = 0.0;  ///< the clearance the way was pushed out to: where it has less, it is in an
                      ///< opening [m]
};

/// Face B's route from its start to its goal, points a sixteenth of the length apart, or nullopt
/// when the problem is not anchored, an end shape is not valid, or its centre line comes closer
/// to the obstacles than the taut way can keep (away from an anchor's base).
std::optional<ThreadingRoute> threadingRoute(PlanningContext& ctx);

}  // namespace defvol
