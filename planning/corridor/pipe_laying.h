#pragma once
// Laying the pipe along a corridor: where its faces go when its centre is at arc length s, and the
// configuration that puts them there. The sampler's way from a route to a deformation.
#include <Eigen/Geometry>

#include "planning/configuration.h"
#include "planning/corridor/corridor.h"

namespace defvol {

/// Face A and face B centres, and their axes (A's pointing towards B, B's outward), in the world.
struct PipeEnds {
  Eigen::Vector3d a, b;
  Eigen::Vector3d axis_a, axis_b;
};

/// The ends of a pipe of arc length `length` laid along the corridor centred at arc length s:
/// forward puts face A at s − length/2 and face B at s + length/2, each axis along the curve
/// (the chord over ± length/6); backward the other way round.
PipeEnds layAlong(const Corridor& corridor, double s, double length, bool forward);

/// The configuration with these ends: face A at ends.a with its x axis along ends.axis_a,
/// rolled by `roll` [rad] about it; the constraint puts face B at ends.b with axis ends.axis_b.
Configuration configurationOf(const PipeEnds& ends, double roll);

}  // namespace defvol
