#pragma once
// A way through the free workspace pulled taut without changing which side of each obstacle it
// passes: the way an anchored cable's face B must take (threading_route.h) is known only up to
// such deformations. Every change sweeps a triangle the clearance field certifies free, so the
// way never jumps an obstacle, however thin.
#include <Eigen/Core>
#include <functional>

namespace defvol {

/// The distance from a point to the nearest obstacle [m] (negative inside one).
using ClearanceField = std::function<double(const Eigen::Vector3d&)>;

/// Is every point of the triangle (a, b, c) at least `keep` from the obstacles? Certified by
/// balls: a triangle lies in the free ball round its centroid when the centroid's clearance
/// less `keep` reaches its farthest corner; else it is split in four, to `depth` levels, and
/// uncertified past them (false: it may or may not be free).
bool triangleFree(const ClearanceField& clearance, const Eigen::Vector3d& a,
                  const Eigen::Vector3d& b, const Eigen::Vector3d& c, double keep, int depth = 5);

struct TautSettings {
  double keep = 0.0;     ///< the least clearance the way keeps [m]; the given way must have it
  double want = 0.0;     ///< the clearance it is pushed out to where there is room [m]
  double spacing = 0.0;  ///< of the result's points [m]
  int smoothing = 40;    ///< sweeps that centre and smooth it after it is pulled taut
};

/// The way through `points` (#P by 3, every point and segment at least settings.keep from the
/// obstacles) pulled taut, its ends kept: resampled at settings.spacing, its corners cut while
/// the triangle a cut sweeps is free (triangleFree), resampled again and, in a few sweeps, each
/// point moved
/// towards its neighbours' middle and out to settings.want from the obstacles, where the
/// triangles the move sweeps are free. Returns #Q by 3, Q ≥ 2.
Eigen::MatrixX3d pullTaut(const Eigen::MatrixX3d& points, const ClearanceField& clearance,
                          const TautSettings& settings);

}  // namespace defvol
