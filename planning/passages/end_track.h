#pragma once
// Following an end shape's own centre line (track.h): the track of the start's or the goal's
// shape is its centre line extended beyond both faces. Slid from the end shape backwards, the
// pipe comes out of the shape the way it would be fed in along it (a hose fed into a U-shaped
// duct ends up as the U; a rod fed into a coil as the coil's arc); slid forwards, it goes out
// through face B's side.
#include "planning/passages/track.h"

namespace defvol {

/// How the track goes on beyond the end shape's faces: straight along the faces' axes (a pipe
/// that ends straight in a straight passage), or on the circle of the centre line's own bend
/// near each face (a pipe that ends on a coil's axis).
enum class Extension { kStraight, kCurved };

/// The track of a shape's centre line, extended by `extension` [m] before face A and after B.
///   centre  #nx by 3 (nx ≥ 3), the centre line in the world (body/centre_line.h), consecutive
///           points distinct
///   axis_a  face A's unit axis in the world, into the pipe; axis_b face B's, outwards
/// Track::a is face A's arc length.
Track endTrack(const Eigen::MatrixX3d& centre, const Eigen::Vector3d& axis_a,
               const Eigen::Vector3d& axis_b, double extension, Extension how);

}  // namespace defvol
