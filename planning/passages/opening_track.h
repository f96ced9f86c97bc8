#pragma once
// The way through an opening for a pipe that lies along a line on either side (track.h): along
// the start's centre line, round onto the opening's axis, through the opening, and round onto
// the goal's centre line — each turn a circular fillet as tight as the limits allow and the
// lines' spacing needs. A pipe slid along it is fed through the opening the way a hand feeds a
// pole from one room into the next: its front bending round into the opening, its back
// following, where no straight pose fits in either room.
#include <optional>

#include "planning/passages/track.h"

namespace defvol {

/// A line through `point` along the unit `direction`, travelled that way.
struct Line {
  Eigen::Vector3d point;
  Eigen::Vector3d direction;
};

/// The track along `from`, through the opening at p along its unit axis t (travelled from the
/// start's side to the goal's), and along `to`: the polyline from `before` [m] back on `from`,
/// its corners where the lines come nearest the opening's axis, on to `after` [m] along `to`,
/// with each corner rounded by a fillet of at most `radius` [m]. Track::a is 0 and length the
/// pipe's. nullopt when the corners do not run from the start's side to the goal's.
std::optional<Track> openingTrack(const Line& from, const Eigen::Vector3d& p,
                                  const Eigen::Vector3d& t, const Line& to, double radius,
                                  double before, double after, double pipe_length);

/// The polyline with each interior corner replaced by a circular fillet of at most `radius`
/// (less where the segments beside it are short: each fillet takes at most half of each),
/// sampled every `spacing` [m] along the arcs. Consecutive points distinct.
std::vector<Eigen::Vector3d> filleted(const std::vector<Eigen::Vector3d>& corners, double radius,
                                      double spacing);

}  // namespace defvol
