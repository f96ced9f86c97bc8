#pragma once
// The constraint solved from a curve: the configuration whose equilibrium centre line follows a
// track most closely. Laying the faces on the track with its tangents (pipe_laying.h) fixes the
// ends only; between them the elastic shape takes its own course (a hose laid on a U-bend's track
// cuts the bend by 6 cm). Here face A stays where the laying put it and the constraint is fitted
// so that the whole centre line follows the track, in least squares against the track's points
// at the same arc lengths, by damped Gauss–Newton (Levenberg–Marquardt) steps, the Jacobian by
// finite differences of warm-started minimizations.
#include <functional>
#include <optional>

#include "planning/corridor/corridor.h"
#include "planning/planning_context.h"

namespace defvol {

struct TrackFit {
  Configuration configuration;
  Deformation deformation;  ///< its equilibrium, from the last accepted step's warm start
  double rms = 0.0;         ///< the centre line's root-mean-square distance from the track [m]
};

/// Fits from `start` (a valid equilibrium `shape` of start.constraint, face A at start.pose) the
/// constraint whose centre line lies on `curve` from arc length `sigma` (face A's) on, each lattice
/// slice at its rest arc length, the constraint kept within the bounds, until good(fit) is true or
/// a step gains under 0.1 %; nullopt when no step improves on the start or good(fit) is false. At
/// most `iterations` Gauss–Newton steps (each 6 minimizations, up to 11 where a limit is near).
std::optional<TrackFit> fitToCurve(PlanningContext& ctx, const Corridor& curve, double sigma,
                                   const Configuration& start, const Deformation& shape,
                                   const std::function<bool(const TrackFit&)>& good,
                                   int iterations = 8);

}  // namespace defvol
