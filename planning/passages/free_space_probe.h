#pragma once
// What the free workspace around an opening looks like, probed point by point: how far a ray
// or a circle goes before it touches an obstacle, an opening's width and height, and the bends
// of a given length whose arc fits them. Sphere tracing throughout: each step as long as the
// clearance where it starts, so no wall is stepped over. The passages (passage_sampler.h) draw
// their arcs from these.
#include <Eigen/Core>
#include <optional>
#include <utility>

#include "geometry/collision_world.h"
#include "planning/passages/arc_track.h"

namespace defvol {

/// How far from p along the unit d the workspace is free, up to cap [m]; a ten-thousandth of
/// cap counts as touching.
double reachFrom(CollisionWorld& world, const Eigen::Vector3d& p, const Eigen::Vector3d& d,
                 double cap);

/// An opening crossed at p along the unit t: its long axis (square to t and to the axis of
/// least width through p), its width along that axis and height across it, and its centre.
struct Opening {
  Eigen::Vector3d long_axis, centre;
  double width = 0.0, height = 0.0;
};
///   cap  the farthest each of the four reaches is traced [m] (the pipe's length)
Opening measureOpening(CollisionWorld& world, const Eigen::Vector3d& p, const Eigen::Vector3d& t,
                       double cap);

/// The normal of the plane round arc.t in which arc's circle (its p, t, κ), walked from p either
/// way, goes farthest (up to `length`) before it comes within `touch` of an obstacle; of those,
/// the one that kept farthest from them. 36 normals over a turn: the sign sets the side the
/// circle's centre is on.
///   touch  the pipe's half-section plus the clearance it must keep [m]
Eigen::Vector3d roomiestNormal(CollisionWorld& world, const ArcTrack& arc, double length,
                               double touch);

/// The curvatures in [0, kappa_max] (at most a half turn over L) whose arc's chord is at most
/// `width` and whose sagitta is at most `height`, or nullopt when there are none: the chord
/// shrinks and the sagitta grows with the curvature, so they are one interval.
std::optional<std::pair<double, double>> fittingCurvatures(double L, double width, double height,
                                                           double kappa_max);

}  // namespace defvol
