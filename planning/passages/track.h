#pragma once
// A track: a curve the pipe's centre line follows, face A at arc length σ and face B a length
// further, its constraint solved from the track's points and tangents there (pipe_laying.h).
// Slid along it, the pipe moves the way a train follows its rails, bending where the track
// bends. The end shapes' own centre lines (end_track.h) and the ways through an opening
// (opening_track.h) are tracks.
#include <vector>

#include "planning/configuration.h"
#include "planning/corridor/corridor.h"

namespace defvol {

struct Track {
  Corridor curve;
  double a = 0.0;       ///< arc length of face A's centre where the track starts its pipe [m]
  double length = 0.0;  ///< of the pipe's centre line, face A to face B [m]
};

/// Face A's arc lengths a + (to − a) k / steps, k = 1 … steps.
std::vector<double> trackArcs(const Track& track, double to, int steps);

/// The pipe along the track with face A at each of the arc lengths: each pose rolled as little
/// as it can be from the one before, the first from `pose`, so the section does not twist along
/// the way.
///   h  the half-chord of the tangents at the faces [m]
std::vector<Configuration> followTrack(const Track& track, const Eigen::Isometry3d& pose,
                                       const std::vector<double>& arcs, double h);

}  // namespace defvol
