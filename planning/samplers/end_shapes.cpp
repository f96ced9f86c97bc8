#include "planning/samplers/end_shapes.h"

#include <algorithm>

#include "core/units.h"

namespace defvol {

namespace {

/// The steepest slant of a straddling placement to its route: about what an opening as wide as
/// two sections in a wall as thick as one admits.
constexpr double kMostSlant = 60.0 * kDegree;

}  // namespace

std::optional<Eigen::Isometry3d> straddlingNarrowPoint(CorridorLaying& laying,
                                                       const PlanningContext& ctx,
                                                       SamplingDraws& draws,
                                                       const PipeConstraint& constraint,
                                                       const Eigen::Vector3d& wide_axis) {
  ompl::RNG& rng = draws.rng();
  const CorridorGuide::Route& route = laying.randomRoute();
  const Corridor& corridor = route.corridor;
  const double s = draws.narrowArc(corridor);
  // The shape's chord (face A's centre to face B's) along the route's local direction at the
  // narrow point, its midpoint on the route, either way round, rolled at random.
  const Eigen::Vector3d a_local = Eigen::Vector3d::Zero(), b_local = constraint.centre();
  const Eigen::Vector3d chord = b_local - a_local;
  if (chord.norm() < 1e-9)
    return std::nullopt;
  const double h = std::max(2.0 * ctx.lattice().spacing()[0], 0.02);
  Eigen::Vector3d dir = (rng.uniform01() < 0.5 ? 1.0 : -1.0) * corridor.tangent(s, h);
  // Half of them at a slant to the route, up to 60°: an opening in a thin wall admits a pipe
  // tilted, and where the room on either side is shallower than the pipe is long, tilted and
  // slid along its own axis is the only way through.
  if (rng.uniform01() < 0.5)
    dir = draws.slanted(dir, rng.uniformReal(0.0, kMostSlant));
  const Eigen::Quaterniond onto = Eigen::Quaterniond::FromTwoVectors(chord.normalized(), dir);
  const auto [sigma, sigma_angle] = laying.noiseFor(corridor.room(s));
  // FromTwoVectors loses orthonormality near antiparallel vectors (1e-6): renormalized, since
  // OMPL's SO(3) insists on unit quaternions.
  const double roll = laying.rollAt(route, s, dir, onto * wide_axis, sigma_angle);
  const Eigen::Matrix3d R = (Eigen::AngleAxisd(roll, dir) * onto).normalized().toRotationMatrix();
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.linear() = R;
  // Half of them slid along that direction by up to ¾ of the chord either way: aligned with the
  // opening but out of it on one side or the other, the poses a rigid slide joins to the
  // straddling ones.
  const double slide = rng.uniform01() < 0.5 ? rng.uniformReal(-0.75, 0.75) * chord.norm() : 0.0;
  pose.translation() = corridor.at(s) + slide * dir - R * (0.5 * (a_local + b_local));
  pose = draws.poseNear(pose, sigma, sigma_angle);
  if (!ctx.problem().bounds.contains(Eigen::Vector3d(pose.translation())))
    return std::nullopt;
  return pose;
}

std::optional<Eigen::Isometry3d> slidAlongOwnAxis(const PlanningContext& ctx, SamplingDraws& draws,
                                                  const PipeConstraint& constraint,
                                                  const Eigen::Isometry3d& end_pose) {
  // Up to one and a half chords either way: a third of these lie wholly beyond where the shape
  // ends, out of a tunnel or a rack it ends in, joined to the end pose by rigid slides along
  // this line. Exactly on it: the end pose is free, and noise would leave a tight passage.
  const Eigen::Vector3d chord = end_pose.linear() * constraint.centre();
  Eigen::Isometry3d pose = end_pose;
  pose.translation() += draws.rng().uniformReal(-1.5, 1.5) * chord;
  if (!ctx.problem().bounds.contains(Eigen::Vector3d(pose.translation())))
    return std::nullopt;
  return pose;
}

std::optional<PipeConstraint> nearAnEnd(const PlanningContext& ctx, SamplingDraws& draws) {
  ompl::RNG& rng = draws.rng();
  const PipeConstraint& end =
      rng.uniform01() < 0.5 ? ctx.problem().start.constraint : ctx.problem().goal.constraint;
  const double sigma = 0.05 * ctx.lattice().length(), sigma_angle = 10.0 * kDegree;
  PipeConstraint c = end;
  c.x += rng.gaussian(0.0, sigma);
  c.y += rng.gaussian(0.0, sigma);
  c.z += rng.gaussian(0.0, sigma);
  c.theta += rng.gaussian(0.0, sigma_angle);
  c.phi += rng.gaussian(0.0, sigma_angle);
  if (!ctx.problem().bounds.contains(c))
    return std::nullopt;
  return c;
}

}  // namespace defvol
