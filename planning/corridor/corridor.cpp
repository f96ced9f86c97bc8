#include "planning/corridor/corridor.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>

namespace defvol {

Corridor::Corridor(std::vector<Eigen::Vector3d> points, std::vector<double> room)
    : points_(std::move(points)), room_(std::move(room)) {
  assert(points_.size() >= 2);
  assert(room_.empty() || room_.size() == points_.size());
  arc_.assign(points_.size(), 0.0);
  for (size_t i = 1; i < points_.size(); ++i) {
    arc_[i] = arc_[i - 1] + (points_[i] - points_[i - 1]).norm();
    assert(arc_[i] > arc_[i - 1]);
  }
  narrow_cdf_.assign(points_.size(), 0.0);
  double total = 0.0;
  for (size_t i = 0; i < points_.size(); ++i) {
    // Unknown room weighs every point alike; a point touching an obstacle is capped.
    const double r = room_.empty() ? 1.0 : std::max(room_[i], 1e-4);
    total += 1.0 / (r * r);
    narrow_cdf_[i] = total;
  }
  for (double& c : narrow_cdf_)
    c /= total;
}

size_t Corridor::segmentAt(double s) const {
  if (s <= 0.0)
    return 0;
  if (s >= length())
    return points_.size() - 2;
  return static_cast<size_t>(std::upper_bound(arc_.begin(), arc_.end(), s) - arc_.begin()) - 1;
}

double Corridor::room(double s) const {
  if (room_.empty())
    return std::numeric_limits<double>::infinity();
  const size_t i = segmentAt(s);
  const double t = std::clamp((s - arc_[i]) / (arc_[i + 1] - arc_[i]), 0.0, 1.0);
  return (1.0 - t) * room_[i] + t * room_[i + 1];
}

double Corridor::narrowArc(double u, double v) const {
  const size_t i =
      std::min(static_cast<size_t>(std::lower_bound(narrow_cdf_.begin(), narrow_cdf_.end(), u) -
                                   narrow_cdf_.begin()),
               points_.size() - 1);
  const double before = i > 0 ? arc_[i] - arc_[i - 1] : 0.0;
  const double after = i + 1 < arc_.size() ? arc_[i + 1] - arc_[i] : 0.0;
  return std::clamp(arc_[i] - 0.5 * before + v * 0.5 * (before + after), 0.0, length());
}

size_t Corridor::pointNear(double s) const {
  const size_t i = segmentAt(s);
  return s - arc_[i] <= arc_[i + 1] - s ? i : i + 1;
}

Eigen::Vector3d Corridor::at(double s) const {
  if (s <= 0.0)
    return points_[0] + s * (points_[1] - points_[0]).normalized();
  const size_t last = points_.size() - 1;
  if (s >= length())
    return points_[last] + (s - length()) * (points_[last] - points_[last - 1]).normalized();
  const size_t i =
      static_cast<size_t>(std::upper_bound(arc_.begin(), arc_.end(), s) - arc_.begin()) - 1;
  const double t = (s - arc_[i]) / (arc_[i + 1] - arc_[i]);
  return (1.0 - t) * points_[i] + t * points_[i + 1];
}

Eigen::Vector3d Corridor::tangent(double s, double h) const {
  return (at(s + h) - at(s - h)).normalized();
}

double Corridor::project(const Eigen::Vector3d& p) const {
  double best = std::numeric_limits<double>::infinity(), best_s = 0.0;
  for (size_t i = 0; i + 1 < points_.size(); ++i) {
    const Eigen::Vector3d d = points_[i + 1] - points_[i];
    const double t = std::clamp((p - points_[i]).dot(d) / d.squaredNorm(), 0.0, 1.0);
    const double dist = (points_[i] + t * d - p).squaredNorm();
    if (dist < best) {
      best = dist;
      best_s = arc_[i] + t * (arc_[i + 1] - arc_[i]);
    }
  }
  return best_s;
}

}  // namespace defvol
