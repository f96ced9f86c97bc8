#include "planning/passages/end_track.h"

#include <cmath>

#include "planning/passages/arc_track.h"

namespace defvol {

namespace {

/// Points of the extension beyond an end at p, leaving along the unit direction t: straight, or
/// on the circle through p, q and r (three points of the centre line from the end inwards)
/// continued past p. Excludes p itself.
std::vector<Eigen::Vector3d> extend(const Eigen::Vector3d& p, const Eigen::Vector3d& t,
                                    const Eigen::Vector3d& q, const Eigen::Vector3d& r,
                                    double extension, Extension how) {
  constexpr int kPoints = 24;
  ArcTrack circle;
  circle.p = p;
  circle.t = t;
  if (how == Extension::kCurved) {
    // The circle through p, q, r: its curvature 2 sin(angle at q) / |p − r|, its plane theirs.
    const Eigen::Vector3d a = p - q, b = r - q;
    const Eigen::Vector3d normal = a.cross(b);
    if (normal.norm() > 1e-9 * a.norm() * b.norm()) {
      circle.kappa = 2.0 * normal.norm() / (a.norm() * b.norm() * (p - r).norm());
      // The centre line bends away from t's continuation towards q's side.
      const Eigen::Vector3d inward = (q - p) - (q - p).dot(t) * t;
      circle.n = t.cross(inward).normalized();
    }
  }
  if (circle.kappa == 0.0)
    circle.n = t.unitOrthogonal();
  std::vector<Eigen::Vector3d> out;
  for (int k = 1; k <= kPoints; ++k)
    out.push_back(circle.at(extension * k / kPoints));
  return out;
}

}  // namespace

Track endTrack(const Eigen::MatrixX3d& centre, const Eigen::Vector3d& axis_a,
               const Eigen::Vector3d& axis_b, double extension, Extension how) {
  const Eigen::Index n = centre.rows();
  const Eigen::Index m = std::max<Eigen::Index>(1, (n - 1) / 8);
  const auto row = [&](Eigen::Index i) { return Eigen::Vector3d(centre.row(i).transpose()); };
  std::vector<Eigen::Vector3d> before =
      extend(row(0), -axis_a, row(m), row(std::min(2 * m, n - 1)), extension, how);
  std::vector<Eigen::Vector3d> points(before.rbegin(), before.rend());
  double length = 0.0;
  for (Eigen::Index i = 0; i < n; ++i) {
    points.push_back(row(i));
    if (i > 0)
      length += (row(i) - row(i - 1)).norm();
  }
  for (const Eigen::Vector3d& p :
       extend(row(n - 1), axis_b, row(n - 1 - m), row(std::max<Eigen::Index>(0, n - 1 - 2 * m)),
              extension, how))
    points.push_back(p);
  // The curve's arc length up to face A is the extension's polyline, a little under `extension`
  // on a circle.
  Corridor curve(std::move(points));
  const double a = curve.arcAt(before.size());
  return {std::move(curve), a, length};
}

}  // namespace defvol
