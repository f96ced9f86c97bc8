#pragma once
// The distance between a convex hull of points and a solid cylinder, to machine precision.
// Bullet's GJK stops on a relative tolerance, which on a cylinder's curved side leaves its
// distances up to 14 µm too large (measured on a 0.1 m cell beside a 0.2 m cylinder): a clearance
// it reports may not be there. This is GJK run on a gap instead: every iteration gives an upper
// bound (a point pair) and a lower bound (a separating plane), and the answer is the lower bound
// once the two agree to 1e-12 m, or after the iteration cap. It is never larger than the truth.
#include <Eigen/Core>

namespace defvol {

struct CylinderDistance {
  /// The distance [m], 0 when the hull and the cylinder overlap (or touch).
  double distance = 0.0;
  /// Witnesses when separated: the hull's nearest point and the cylinder's, in the cylinder's
  /// frame (their distance is an upper bound within 1e-12 m of `distance`).
  Eigen::Vector3d on_hull = Eigen::Vector3d::Zero(), on_cylinder = Eigen::Vector3d::Zero();
  bool overlap = false;
};

/// P  #P by 3, the hull's points in the cylinder's frame (axis z, centred on the origin)
/// The cylinder: radius > 0, half_height > 0.
CylinderDistance hullCylinderDistance(const Eigen::Matrix<double, Eigen::Dynamic, 3>& P,
                                      double radius, double half_height);

/// The exact distance from point p (the cylinder's frame) to the solid cylinder, 0 inside.
double pointCylinderDistance(const Eigen::Vector3d& p, double radius, double half_height);

}  // namespace defvol
