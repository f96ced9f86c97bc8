#pragma once
// A corridor: a polyline through the free workspace with arc-length parametrization and the
// clearance at its points (grid_search.h finds one; pipe_laying.h lays the pipe along it).
#include <Eigen/Core>
#include <vector>

namespace defvol {

/// A polyline with arc-length parametrization, extended straight beyond both ends.
class Corridor {
 public:
  /// points  #P by 3 (P ≥ 2), consecutive points distinct
  /// room    #P clearances at the points [m], or empty when unknown
  explicit Corridor(std::vector<Eigen::Vector3d> points, std::vector<double> room = {});
  double length() const { return arc_.back(); }
  /// The point at arc length s (any real s: straight extrapolation before 0 and after length).
  Eigen::Vector3d at(double s) const;
  /// The unit direction of travel at s, as the chord over [s − h, s + h].
  Eigen::Vector3d tangent(double s, double h) const;
  /// Arc length of the curve point nearest to p.
  double project(const Eigen::Vector3d& p) const;
  const std::vector<Eigen::Vector3d>& points() const { return points_; }
  /// The arc length up to point i.
  double arcAt(size_t i) const { return arc_[i]; }
  /// The index of the point nearest to arc length s along the curve.
  size_t pointNear(double s) const;
  /// The clearance at arc length s, interpolated between points (+inf when unknown) [m].
  double room(double s) const;
  /// An arc length where the corridor squeezes through: point i drawn with probability
  /// proportional to 1 / room_i², then moved uniformly within half a segment either side.
  ///   u, v  two uniform numbers in [0, 1)
  double narrowArc(double u, double v) const;

 private:
  size_t segmentAt(double s) const;
  std::vector<Eigen::Vector3d> points_;
  std::vector<double> arc_;         ///< arc_[i]: length up to points_[i]
  std::vector<double> room_;        ///< room_[i]: clearance at points_[i], or empty
  std::vector<double> narrow_cdf_;  ///< cumulative 1 / room², normalized
};

}  // namespace defvol
