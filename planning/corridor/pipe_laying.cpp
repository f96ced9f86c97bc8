#include "planning/corridor/pipe_laying.h"

#include <algorithm>
#include <cmath>

namespace defvol {

PipeEnds layAlong(const Corridor& corridor, double s, double length, bool forward) {
  const double h = length / 6.0;
  const double sa = forward ? s - 0.5 * length : s + 0.5 * length;
  const double sb = forward ? s + 0.5 * length : s - 0.5 * length;
  const double sign = forward ? 1.0 : -1.0;
  return {corridor.at(sa), corridor.at(sb), sign * corridor.tangent(sa, h),
          sign * corridor.tangent(sb, h)};
}

Configuration configurationOf(const PipeEnds& ends, double roll) {
  const Eigen::Vector3d x = ends.axis_a.normalized();
  // Any y perpendicular to x; the roll then turns it about x.
  const Eigen::Vector3d helper =
      std::abs(x.z()) < 0.9 ? Eigen::Vector3d::UnitZ() : Eigen::Vector3d::UnitY();
  const Eigen::Vector3d y = helper.cross(x).normalized();
  Eigen::Matrix3d R;
  R << x, y, x.cross(y);
  Configuration cfg;
  cfg.pose.linear() = Eigen::AngleAxisd(roll, x).toRotationMatrix() * R;
  cfg.pose.translation() = ends.a;
  const Eigen::Vector3d centre = cfg.pose.linear().transpose() * (ends.b - ends.a);
  const Eigen::Vector3d axis = cfg.pose.linear().transpose() * ends.axis_b.normalized();
  cfg.constraint = PipeConstraint::pointing(centre, axis);
  return cfg;
}

}  // namespace defvol
