#include "planning/corridor/opening_axis.h"

#include <cmath>
#include <limits>

#include "core/units.h"

namespace defvol {

Eigen::Vector3d openingLongAxis(CollisionWorld& world, const Eigen::Vector3d& p,
                                const Eigen::Vector3d& tangent, double half_width, int directions) {
  // Any pair of unit vectors square to the tangent and to each other spans the section's plane.
  const Eigen::Vector3d u = tangent.unitOrthogonal(), v = tangent.cross(u);
  Eigen::Vector3d best = u;
  double best_room = -std::numeric_limits<double>::infinity();
  for (int k = 0; k < directions; ++k) {
    const double a = kPi * k / directions;
    const Eigen::Vector3d d = std::cos(a) * u + std::sin(a) * v;
    const double room = world.pointClearance(p + half_width * d, half_width) +
                        world.pointClearance(p - half_width * d, half_width);
    if (room > best_room) {
      best_room = room;
      best = d;
    }
  }
  return best;
}

double rollOnto(const Eigen::Vector3d& x, const Eigen::Vector3d& from, const Eigen::Vector3d& to) {
  const Eigen::Vector3d f = from - from.dot(x) * x, t = to - to.dot(x) * x;
  if (f.norm() < 1e-9 || t.norm() < 1e-9)
    return 0.0;
  return std::atan2(f.cross(t).dot(x), f.dot(t));
}

}  // namespace defvol
