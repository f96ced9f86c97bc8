#include "planning/configuration.h"

#include <algorithm>
#include <cmath>

namespace defvol {

namespace {

/// "" when lo <= v <= hi (v finite), else what is wrong with the key's value.
std::string outside(const char* key, double v, double lo, double hi) {
  if (std::isfinite(v) && v >= lo && v <= hi)
    return "";
  return std::string(key) + " is " + formatNumber(v) + ", outside " + formatNumber(lo) + " to " +
         formatNumber(hi);
}

}  // namespace

Status PlannerSettings::validate() const {
  const std::string problems[] = {
      outside("range", range, 1e-12, 100.0),
      outside("nodes_per_deformation", nodes_per_deformation, 1, 100000),
      outside("neighbours", neighbours, 1, 10000),
      outside("rigid_neighbours", rigid_neighbours, 0, 10000),
      outside("max_deforming_edge", max_deforming_edge, 0.0, 1e3),
      outside("enhancement_nodes", enhancement_nodes, 0, 10000000),
      outside("time_limit", time_limit, 1e-12, kMaxTimeLimit),
      outside("resolution", resolution, kMinResolution, 1.0),
      outside("bridge_fraction", bridge_fraction, 0.0, 1.0),
      outside("corridor_fraction", corridor_fraction, 0.0, 1.0),
      outside("end_shape_fraction", end_shape_fraction, 0.0, 1.0 - corridor_fraction + 1e-12),
      outside("corridors", corridors, 0, 20),
      outside("passages", passages, 0, 1000),
      outside("threads", threads, 1, 65536),
  };
  for (const std::string& p : problems)
    if (!p.empty())
      return Error{"planner setting " + p};
  if (!validSeed(seed))
    return Error{std::string("planner setting seed: ") + kSeedRule + ", got " +
                 std::to_string(seed)};
  return Ok{};
}

bool Bounds::circularTheta() const {
  return constraint_max[3] - constraint_min[3] >= 2.0 * M_PI * (1.0 - 1e-12);
}

bool Bounds::contains(const PipeConstraint& c) const {
  const double v[5] = {c.x, c.y, c.z, c.theta, c.phi};
  const bool circular = circularTheta();
  for (int d = 0; d < 5; ++d) {
    if (d == 3 && circular)
      continue;
    if (!(v[d] >= constraint_min[d] - 1e-12 && v[d] <= constraint_max[d] + 1e-12))
      return false;
  }
  return true;
}

PipeConstraint Bounds::clamp(const PipeConstraint& c) const {
  double v[5] = {c.x, c.y, c.z, c.theta, c.phi};
  for (int d = 0; d < 5; ++d)
    if (d != 3 || !circularTheta())
      v[d] = std::clamp(v[d], constraint_min[d], constraint_max[d]);
  return {v[0], v[1], v[2], v[3], v[4]};
}

double thetaChange(double from, double to, bool circular) {
  return circular ? std::remainder(to - from, 2.0 * M_PI) : to - from;
}

bool Bounds::contains(const Eigen::Vector3d& p) const {
  for (int a = 0; a < 3; ++a)
    if (!(p[a] >= position_min[a] - 1e-12 && p[a] <= position_max[a] + 1e-12))
      return false;
  return true;
}

}  // namespace defvol

namespace defvol {

double stepBound(const std::array<double, 3>& spacing, double resolution) {
  return resolution * std::min(spacing[1], spacing[2]);
}

bool nearlySame(const PipeConstraint& a, const PipeConstraint& b) {
  constexpr double kTolerance = 1e-9;
  return std::abs(a.x - b.x) <= kTolerance && std::abs(a.y - b.y) <= kTolerance &&
         std::abs(a.z - b.z) <= kTolerance && std::abs(a.theta - b.theta) <= kTolerance &&
         std::abs(a.phi - b.phi) <= kTolerance;
}

bool nearlySame(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b) {
  return (a.translation() - b.translation()).norm() <= 1e-9 &&
         (a.linear() - b.linear()).norm() <= 1e-9;
}

bool sameConstraint(const PipeConstraint& p, const PipeConstraint& q) {
  return p.x == q.x && p.y == q.y && p.z == q.z && p.theta == q.theta && p.phi == q.phi;
}

namespace {

/// The pose a fraction t of the way from a to b: its translation linearly, its rotation along the
/// shortest arc (slerp).
Eigen::Isometry3d slerped(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b, double t) {
  const Eigen::Quaterniond qa(a.linear()), qb(b.linear());
  Eigen::Isometry3d c = Eigen::Isometry3d::Identity();
  c.linear() = qa.slerp(t, qb).toRotationMatrix();
  c.translation() = (1.0 - t) * a.translation() + t * b.translation();
  return c;
}

}  // namespace

Configuration interpolate(const Configuration& a, const Configuration& b, double t,
                          bool circular_theta) {
  Configuration c;
  const PipeConstraint &p = a.constraint, &q = b.constraint;
  c.constraint = {p.x + t * (q.x - p.x), p.y + t * (q.y - p.y), p.z + t * (q.z - p.z),
                  p.theta + t * thetaChange(p.theta, q.theta, circular_theta),
                  p.phi + t * (q.phi - p.phi)};
  // At the end exactly the end's own θ (on a circle the sum differs from it by 2π).
  if (t == 1.0 && circular_theta)
    c.constraint.theta = q.theta;
  if (t == 0.0) {
    c.pose = a.pose;
  } else if (t == 1.0) {
    c.pose = b.pose;
  } else {
    // While the shape changes, a face that nearly stays (moves under a quarter of what the
    // other does) is moved from its pose to its pose and the other follows the constraint: a
    // pole whose front stays at the far wall while its tail swings out of a window is held by
    // its front (face A's pose interpolated swings the front through the wall). Otherwise,
    // and in a rigid motion (conservative advancement bounds its speed about face A's origin,
    // local_planner.cpp), face A's pose is interpolated, as the paper does.
    constexpr double kNearlyStays = 0.25;
    if (!sameConstraint(p, q)) {
      const Eigen::Isometry3d ba = a.pose * p.faceB(), bb = b.pose * q.faceB();
      if ((bb.translation() - ba.translation()).norm() <
          kNearlyStays * (b.pose.translation() - a.pose.translation()).norm()) {
        c.pose = slerped(ba, bb, t) * c.constraint.faceB().inverse();
        return c;
      }
    }
    c.pose = slerped(a.pose, b.pose, t);
  }
  return c;
}

}  // namespace defvol
