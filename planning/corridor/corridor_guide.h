#pragma once
// The corridors a plan's sampler lays the pipe along (pipe_laying.h): searched from the start to
// the goal through the problem's workspace (grid_search.h), with the way the pipe lies along each
// and, where a route is too narrow for the section at any roll, the opening's long axis.
#include <Eigen/Core>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "planning/corridor/corridor.h"
#include "planning/planning_context.h"

namespace defvol {

/// Corridors and which way the pipe lies along each: direction +1 when face B leads (is further
/// along the curve than face A) at both start and goal, −1 when A leads at both, 0 when they
/// disagree. For an anchored object the corridors are face B's (from where B starts to where it
/// ends).
struct CorridorGuide {
  struct Route {
    Corridor corridor;
    int direction = 0;
    /// Per point of the corridor, where it is too narrow for the section at any roll: the
    /// opening's long axis there (opening_axis.h), along which the section's width must lie;
    /// elsewhere zero. Empty when the routes have room for any roll.
    std::vector<Eigen::Vector3d> across;
    /// The long axis at arc length s, or nullptr where any roll fits.
    const Eigen::Vector3d* acrossAt(double s) const;
  };
  std::vector<Route> routes;  ///< at least one
  bool anchored = false;
  double min_clearance = 0.0;  ///< the clearance the routes were searched with [m]
};

struct GuideSearch {
  std::optional<CorridorGuide> guide;  ///< none with the corridor off, or when there is no route
  CorridorStats stats;                 ///< what the search did (zero when none was made)
};

/// The corridors from start to goal: for a free object, of the shape's centroid (or, when no
/// route can start there — a bent shape's centroid may lie in the wall it straddles — of the
/// mid-point of its centre line), with the way the pipe lies along each; for an anchored one, of
/// face B's centre, with the way B faces.
/// No guide with the corridor off or when the workspace holds none.
GuideSearch corridorGuide(PlanningContext& ctx, const std::function<bool()>& stop);

}  // namespace defvol
