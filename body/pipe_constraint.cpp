#include "body/pipe_constraint.h"

#include <algorithm>
#include <cmath>
#include <string>

namespace defvol {

Eigen::Matrix3d PipeConstraint::rotation() const {
  return (Eigen::AngleAxisd(theta, Eigen::Vector3d::UnitZ()) *
          Eigen::AngleAxisd(-phi, Eigen::Vector3d::UnitY()))
      .toRotationMatrix();
}

Eigen::Isometry3d PipeConstraint::faceB() const {
  Eigen::Isometry3d frame = Eigen::Isometry3d::Identity();
  frame.linear() = rotation();
  frame.translation() = centre();
  return frame;
}

PipeConstraint PipeConstraint::between(const Eigen::Isometry3d& face_a,
                                       const Eigen::Isometry3d& face_b) {
  const Eigen::Isometry3d local = face_a.inverse() * face_b;
  return pointing(local.translation(), local.linear().col(0));
}

PipeConstraint PipeConstraint::pointing(const Eigen::Vector3d& centre,
                                        const Eigen::Vector3d& axis) {
  // B's axis is (cos φ cos θ, cos φ sin θ, sin φ).
  return {centre.x(), centre.y(), centre.z(), std::atan2(axis.y(), axis.x()),
          std::asin(std::clamp(axis.z(), -1.0, 1.0))};
}

Status PipeConstraint::validate(const Lattice& lattice) const {
  const double v[5] = {x, y, z, theta, phi};
  const char* names[5] = {"x", "y", "z", "theta", "phi"};
  for (int i = 0; i < 5; ++i) {
    if (!std::isfinite(v[i])) {
      return Error{std::string("pipe constraint ") + names[i] + " must be finite, got " +
                   formatNumber(v[i])};
    }
  }
  // Beyond a turn either way θ means nothing new, and |φ| > 90° is another (θ, φ) pair.
  if (std::abs(theta) > 2.0 * M_PI * (1.0 + 1e-12))
    return Error{"pipe constraint theta is " + formatNumber(theta * 180.0 / M_PI) +
                 " degrees; give it within [-360, 360]"};
  if (std::abs(phi) > 0.5 * M_PI * (1.0 + 1e-12))
    return Error{"pipe constraint phi is " + formatNumber(phi * 180.0 / M_PI) +
                 " degrees; give it within [-90, 90]"};
  // Face B a thousand lengths away stretches the object a thousandfold: no material model means
  // anything there, and the energy overflows long before.
  const double max_distance = 1e3 * lattice.length();
  if (centre().stableNorm() > max_distance)
    return Error{"pipe constraint puts face B " + formatNumber(centre().stableNorm()) +
                 " m from face A, over a thousand times the object's length (" +
                 formatNumber(lattice.length()) + " m); bring it within " +
                 formatNumber(max_distance) + " m"};
  const double min_distance = 1e-3 * lattice.length();
  if (centre().norm() < min_distance) {
    return Error{"pipe constraint puts face B's centre on face A's (distance " +
                 formatNumber(centre().norm()) + " m); move it at least " +
                 formatNumber(min_distance) + " m away"};
  }
  return Ok{};
}

FixedMasses PipeConstraint::fixedMasses(const Lattice& lattice) const {
  const std::vector<int> a = lattice.face(0);
  const std::vector<int> b = lattice.face(lattice.nx() - 1);
  FixedMasses out;
  out.indices = a;
  out.indices.insert(out.indices.end(), b.begin(), b.end());
  out.targets.resize(out.indices.size(), 3);
  const Positions& rest = lattice.rest();
  for (size_t r = 0; r < a.size(); ++r)
    out.targets.row(r) = rest.row(a[r]);
  const Eigen::Matrix3d R = rotation();
  const Eigen::Vector3d c = centre();
  const double xb = lattice.length();
  for (size_t r = 0; r < b.size(); ++r) {
    Eigen::Vector3d offset = rest.row(b[r]).transpose();
    offset.x() -= xb;
    out.targets.row(a.size() + r) = (c + R * offset).transpose();
  }
  return out;
}

}  // namespace defvol
