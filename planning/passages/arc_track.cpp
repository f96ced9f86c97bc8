#include "planning/passages/arc_track.h"

#include <algorithm>
#include <cmath>

namespace defvol {

namespace {

/// The in-plane unit normal at p, towards the circle's centre.
Eigen::Vector3d inward(const ArcTrack& track) {
  return track.n.cross(track.t).normalized();
}

/// sin(x)/x and (1 − cos x)/x, each the limit at x = 0 (a straight pipe).
double sinc(double x) {
  return std::abs(x) < 1e-8 ? 1.0 - x * x / 6.0 : std::sin(x) / x;
}
double cosc(double x) {
  return std::abs(x) < 1e-8 ? 0.5 * x : (1.0 - std::cos(x)) / x;
}

}  // namespace

Eigen::Vector3d ArcTrack::at(double sigma) const {
  const double a = kappa * sigma;
  return p + sigma * (sinc(a) * t + cosc(a) * inward(*this));
}

Eigen::Vector3d ArcTrack::tangent(double sigma) const {
  const double a = kappa * sigma;
  return std::cos(a) * t + std::sin(a) * inward(*this);
}

PipeConstraint arcConstraint(double kappa, double length, int normal_axis) {
  const double a = kappa * length;
  const double along = length * sinc(a), across = length * cosc(a);
  // B's axis is (cos φ cos θ, cos φ sin θ, sin φ) (pipe_constraint.h).
  if (normal_axis == 2)
    return {along, across, 0.0, std::atan2(std::sin(a), std::cos(a)), 0.0};
  const Eigen::Vector3d axis(std::cos(a), 0.0, std::sin(a));
  return {along, 0.0, across, std::atan2(axis.y(), axis.x()),
          std::asin(std::clamp(axis.z(), -1.0, 1.0))};
}

Configuration onArc(const ArcTrack& track, double sigma_a, double length) {
  const Eigen::Vector3d x = track.tangent(sigma_a);
  const Eigen::Vector3d towards_centre = track.n.cross(x);
  Eigen::Matrix3d R;
  if (track.normal_axis == 2)
    R << x, towards_centre, track.n;  // bends towards +y
  else
    R << x, -track.n, towards_centre;  // bends towards +z: y = z × x = −n
  Configuration cfg;
  cfg.constraint = arcConstraint(track.kappa, length, track.normal_axis);
  cfg.pose.linear() = R;
  cfg.pose.translation() = track.at(sigma_a);
  return cfg;
}

}  // namespace defvol
