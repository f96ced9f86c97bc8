#pragma once
// Which way an opening runs across a route: the direction, square to the route, along which a
// section's half-width laid out from the route's point both ways keeps the most room.
//
// Why: a flat section (a strip, a plate) passes a slot only with its width along the slot, to
// within a few degrees of roll — a random roll hits that about once in ten, and three such
// angles at once about once in a thousand. The corridor says where the slot is; this says which
// way it runs, so that the sampler can roll the section to match.
#include <Eigen/Geometry>

#include "geometry/collision_world.h"

namespace defvol {

/// The unit direction square to `tangent` (unit) in which the points p ± half_width · d are
/// farthest from the obstacles (the sum of their signed clearances, each at most half_width),
/// among `directions` directions at even angles over half a turn.
Eigen::Vector3d openingLongAxis(CollisionWorld& world, const Eigen::Vector3d& p,
                                const Eigen::Vector3d& tangent, double half_width,
                                int directions = 36);

/// The roll about the unit axis x that turns `from` onto the part of `to` square to x [rad];
/// 0 when `to` runs along x.
double rollOnto(const Eigen::Vector3d& x, const Eigen::Vector3d& from, const Eigen::Vector3d& to);

}  // namespace defvol
