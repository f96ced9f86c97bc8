#include "planning/deformation_sampler.h"

#include <ompl/base/SpaceInformation.h>

#include <algorithm>
#include <cmath>

#include "core/units.h"
#include "planning/corridor/opening_axis.h"

namespace defvol {

namespace ob = ompl::base;

namespace {

/// The steepest slant of a straddling placement to its route: about what an opening as wide as
/// two sections in a wall as thick as one admits.
constexpr double kMostSlant = 60.0 * kDegree;

}  // namespace

DeformationSampler::DeformationSampler(const ob::SpaceInformation* si,
                                       const ConfigurationSpace& space, PlanningContext& ctx,
                                       std::uint32_t seed, const CorridorGuide* guide)
    : ob::ValidStateSampler(si),
      space_(space),
      ctx_(ctx),
      uniform_(si->allocStateSampler()),
      guide_(guide && !guide->routes.empty() ? guide : nullptr) {
  // uniform_ comes from ConfigurationSpace's allocator, seeded per run; rng_ from the run too.
  name_ = "deformation";
  rng_.setLocalSeed(seed);
  const Positions& rest = ctx.lattice().rest();
  const Eigen::Array3d extent =
      rest.colwise().maxCoeff().transpose().array() - rest.colwise().minCoeff().transpose().array();
  wide_axis_ = extent.y() >= extent.z() ? Eigen::Vector3d::UnitY() : Eigen::Vector3d::UnitZ();
}

const CorridorGuide::Route& DeformationSampler::randomRoute() {
  const auto n = static_cast<int>(guide_->routes.size());
  return guide_->routes[static_cast<size_t>(n == 1 ? 0 : rng_.uniformInt(0, n - 1))];
}

double DeformationSampler::randomArc(const Corridor& corridor) {
  if (ctx_.settings().narrow_laying && rng_.uniform01() < 0.5)
    return narrowArc(corridor);
  return rng_.uniformReal(0.0, corridor.length());
}

// Two or three draws in one call's arguments would be drawn in the compiler's order of
// evaluation, which C++ leaves unspecified (GCC goes right to left, clang left to right): the
// same seed gave another path under clang. These draw one by one, last argument first, the
// order GCC used when the stored paths (tests/test_path_hash.cpp) were planned.
double DeformationSampler::narrowArc(const Corridor& corridor) {
  const double v = rng_.uniform01();
  const double u = rng_.uniform01();
  return corridor.narrowArc(u, v);
}

Eigen::Vector3d DeformationSampler::gaussianVector() {
  const double z = rng_.gaussian01();
  const double y = rng_.gaussian01();
  const double x = rng_.gaussian01();
  return {x, y, z};
}

std::pair<double, double> DeformationSampler::noiseFor(double room) const {
  // The room beyond what the section needs is how far the pipe may stray from the route; a
  // third of it keeps most samples inside, and the open workspace caps it at the old 5 % of L
  // and 10°.
  const double L = ctx_.lattice().length();
  if (!ctx_.settings().narrow_laying)
    return {0.05 * L, 10.0 * kDegree};
  const double slack = std::max(0.0, room - guide_->min_clearance);
  const double sigma = std::clamp(0.3 * slack, 0.002, 0.05 * L);
  const double sigma_angle = std::clamp(std::atan2(slack, 0.25 * L), 1.0 * kDegree, 10.0 * kDegree);
  return {sigma, sigma_angle};
}

Eigen::Vector3d DeformationSampler::turned(const Eigen::Vector3d& v, double sigma_angle) {
  const Eigen::Vector3d axis = gaussianVector();
  if (axis.norm() < 1e-12)
    return v;
  return Eigen::AngleAxisd(rng_.gaussian(0.0, sigma_angle), axis.normalized()) * v;
}

bool DeformationSampler::newDeformation() {
  // A few tries per call, so that PRM's termination condition is checked between them.
  ob::State* scratch = si_->allocState();
  const PlannerSettings& settings = ctx_.settings();
  bool found = false;
  for (int attempt = 0; attempt < 4 && !found; ++attempt) {
    laid_pose_.reset();
    PipeConstraint c;
    const double r = rng_.uniform01();
    const bool end_shapes = !space_.anchored() && settings.end_shape_fraction > 0.0;
    if (guide_ && r < settings.corridor_fraction) {
      const std::optional<Configuration> laid =
          guide_->anchored ? alongFaceBCorridor() : alongCorridor();
      if (!laid)
        continue;
      ++ctx_.stats.deformations_laid;
      ++ctx_.stats.deformations_sampled;
      kind_ = Kind::kLaid;
      c = laid->constraint;
      laid_pose_ = laid->pose;
    } else if (end_shapes && r < settings.corridor_fraction + settings.end_shape_fraction) {
      kind_ = Kind::kEndShape;
      const Configuration& end =
          rng_.uniform01() < 0.5 ? ctx_.problem().start : ctx_.problem().goal;
      c = end.constraint;
      end_pose_ = end.pose;
      ++ctx_.stats.end_shapes_placed;
    } else if (space_.anchored() && settings.end_shape_fraction > 0.0 &&
               r < settings.corridor_fraction + settings.end_shape_fraction) {
      kind_ = Kind::kUniform;
      const std::optional<PipeConstraint> near = nearAnEnd();
      if (!near)
        continue;
      c = *near;
      ++ctx_.stats.deformations_sampled;
    } else {
      kind_ = Kind::kUniform;
      uniform_->sampleUniform(scratch);
      c = space_.configuration(scratch).constraint;
      ++ctx_.stats.deformations_sampled;
    }
    const Deformation& d = ctx_.deformation(c);
    if (!d.valid())
      continue;
    if (kind_ != Kind::kEndShape)
      ++ctx_.stats.deformations_valid;
    if (kind_ == Kind::kLaid)
      ++ctx_.stats.deformations_laid_valid;
    current_ = c;
    current_shape_ = d.shape;
    ctx_.markNode(c);
    // A laid deformation comes with its pose: a few placements near it (joined to each other
    // by rigid edges), not elsewhere, which would waste the corridor.
    const int n = space_.anchored() ? 1 : settings.nodes_per_deformation;
    placements_left_ = kind_ == Kind::kLaid ? std::min(n, settings.narrow_laying ? 3 : 1) : n;
    found = true;
  }
  si_->freeState(scratch);
  return found;
}

std::optional<PipeConstraint> DeformationSampler::nearAnEnd() {
  const PipeConstraint& end =
      rng_.uniform01() < 0.5 ? ctx_.problem().start.constraint : ctx_.problem().goal.constraint;
  const double sigma = 0.05 * ctx_.lattice().length(), sigma_angle = 10.0 * kDegree;
  PipeConstraint c = end;
  c.x += rng_.gaussian(0.0, sigma);
  c.y += rng_.gaussian(0.0, sigma);
  c.z += rng_.gaussian(0.0, sigma);
  c.theta += rng_.gaussian(0.0, sigma_angle);
  c.phi += rng_.gaussian(0.0, sigma_angle);
  if (!ctx_.problem().bounds.contains(c))
    return std::nullopt;
  return c;
}

std::optional<Configuration> DeformationSampler::alongCorridor() {
  // Where the pipe lies and which way round; then each end is moved and turned a little, so
  // the samples cover the corridor's section and not only its centre line (a pipe rounding a
  // corner has its ends towards the outer walls), by as much as the room there allows.
  const CorridorGuide::Route& route = randomRoute();
  const Corridor& corridor = route.corridor;
  const double length = ctx_.lattice().length();
  const double s = randomArc(corridor);
  const bool forward = route.direction > 0 || (route.direction == 0 && rng_.uniform01() < 0.5);
  PipeEnds ends = layAlong(corridor, s, length, forward);
  const auto [sigma_a, angle_a] =
      noiseFor(corridor.room(forward ? s - 0.5 * length : s + 0.5 * length));
  const auto [sigma_b, angle_b] =
      noiseFor(corridor.room(forward ? s + 0.5 * length : s - 0.5 * length));
  const auto [sigma_mid, angle_mid] = noiseFor(corridor.room(s));
  for (int a = 0; a < 3; ++a) {
    ends.a[a] += rng_.gaussian(0.0, sigma_a);
    ends.b[a] += rng_.gaussian(0.0, sigma_b);
  }
  ends.axis_a = turned(ends.axis_a, angle_a);
  ends.axis_b = turned(ends.axis_b, angle_b);
  laid_sigma_ = std::min(0.02 * length, sigma_mid);
  laid_sigma_angle_ = std::min(3.0 * kDegree, angle_mid);
  const Eigen::Vector3d wide = configurationOf(ends, 0.0).pose.linear() * wide_axis_;
  const Configuration cfg =
      configurationOf(ends, rollAt(route, s, ends.axis_a.normalized(), wide, angle_mid));
  const Bounds& bounds = ctx_.problem().bounds;
  if (!bounds.contains(cfg.constraint) || !bounds.contains(Eigen::Vector3d(cfg.pose.translation())))
    return std::nullopt;
  return cfg;
}

std::optional<Configuration> DeformationSampler::alongFaceBCorridor() {
  // Face B on its route, its outward axis along the way B travels there (or against it, as at
  // the start and the goal); the rest of the cable is the physics' business.
  const CorridorGuide::Route& route = randomRoute();
  const Corridor& corridor = route.corridor;
  const double s = randomArc(corridor);
  const auto [sigma, sigma_angle] = noiseFor(corridor.room(s));
  Eigen::Vector3d b = corridor.at(s);
  for (int a = 0; a < 3; ++a)
    b[a] += rng_.gaussian(0.0, sigma);
  const double h = 2.0 * ctx_.lattice().spacing()[0];
  const bool along = route.direction > 0 || (route.direction == 0 && rng_.uniform01() < 0.5);
  const Eigen::Vector3d axis =
      turned((along ? 1.0 : -1.0) * corridor.tangent(s, h), sigma_angle).normalized();
  const Eigen::Isometry3d& anchor = *ctx_.problem().anchor;
  const Eigen::Vector3d centre = anchor.inverse() * b;
  const Eigen::Vector3d local = anchor.linear().transpose() * axis;
  Configuration cfg;
  cfg.pose = anchor;
  cfg.constraint = {centre.x(), centre.y(), centre.z(), std::atan2(local.y(), local.x()),
                    std::asin(std::clamp(local.z(), -1.0, 1.0))};
  laid_sigma_ = laid_sigma_angle_ = 0.0;
  if (!ctx_.problem().bounds.contains(cfg.constraint))
    return std::nullopt;
  return cfg;
}

Eigen::Vector3d DeformationSampler::slanted(const Eigen::Vector3d& dir, double angle) {
  const Eigen::Vector3d v = gaussianVector();
  Eigen::Vector3d axis = v - v.dot(dir) * dir;
  if (axis.norm() < 1e-9)
    axis = dir.unitOrthogonal();
  return Eigen::AngleAxisd(angle, axis.normalized()) * dir;
}

std::optional<Eigen::Isometry3d> DeformationSampler::straddlingNarrowPoint() {
  const CorridorGuide::Route& route = randomRoute();
  const Corridor& corridor = route.corridor;
  const double s = narrowArc(corridor);
  // The shape's chord (face A's centre to face B's) along the route's local direction at the
  // narrow point, its midpoint on the route, either way round, rolled at random.
  const Eigen::Vector3d a_local = Eigen::Vector3d::Zero(), b_local = current_.centre();
  const Eigen::Vector3d chord = b_local - a_local;
  if (chord.norm() < 1e-9)
    return std::nullopt;
  const double h = std::max(2.0 * ctx_.lattice().spacing()[0], 0.02);
  Eigen::Vector3d dir = (rng_.uniform01() < 0.5 ? 1.0 : -1.0) * corridor.tangent(s, h);
  // Half of them at a slant to the route, up to 60°: an opening in a thin wall admits a pipe
  // tilted, and where the room on either side is shallower than the pipe is long, tilted and
  // slid along its own axis is the only way through.
  if (rng_.uniform01() < 0.5)
    dir = slanted(dir, rng_.uniformReal(0.0, kMostSlant));
  const Eigen::Quaterniond onto = Eigen::Quaterniond::FromTwoVectors(chord.normalized(), dir);
  const auto [sigma, sigma_angle] = noiseFor(corridor.room(s));
  // FromTwoVectors loses orthonormality near antiparallel vectors (1e-6): renormalized, since
  // OMPL's SO(3) insists on unit quaternions.
  const double roll = rollAt(route, s, dir, onto * wide_axis_, sigma_angle);
  const Eigen::Matrix3d R = (Eigen::AngleAxisd(roll, dir) * onto).normalized().toRotationMatrix();
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.linear() = R;
  // Half of them slid along that direction by up to ¾ of the chord either way: aligned with the
  // opening but out of it on one side or the other, the poses a rigid slide joins to the
  // straddling ones.
  const double slide = rng_.uniform01() < 0.5 ? rng_.uniformReal(-0.75, 0.75) * chord.norm() : 0.0;
  pose.translation() = corridor.at(s) + slide * dir - R * (0.5 * (a_local + b_local));
  pose = poseNear(pose, sigma, sigma_angle);
  if (!ctx_.problem().bounds.contains(Eigen::Vector3d(pose.translation())))
    return std::nullopt;
  return pose;
}

std::optional<Eigen::Isometry3d> DeformationSampler::slidAlongOwnAxis() {
  // Up to one and a half chords either way: a third of these lie wholly beyond where the shape
  // ends, out of a tunnel or a rack it ends in, joined to the end pose by rigid slides along
  // this line. Exactly on it: the end pose is free, and noise would leave a tight passage.
  const Eigen::Vector3d chord = end_pose_.linear() * current_.centre();
  Eigen::Isometry3d pose = end_pose_;
  pose.translation() += rng_.uniformReal(-1.5, 1.5) * chord;
  if (!ctx_.problem().bounds.contains(Eigen::Vector3d(pose.translation())))
    return std::nullopt;
  return pose;
}

double DeformationSampler::rollAt(const CorridorGuide::Route& route, double s,
                                  const Eigen::Vector3d& x, const Eigen::Vector3d& wide,
                                  double sigma_angle) {
  const Eigen::Vector3d* across = route.acrossAt(s);
  if (!across)
    return rng_.uniformReal(-kPi, kPi);
  const double flip = rng_.uniform01() < 0.5 ? kPi : 0.0;
  return rollOnto(x, wide, *across) + flip + rng_.gaussian(0.0, sigma_angle);
}

Eigen::Isometry3d DeformationSampler::uniformPose(ob::State* scratch) {
  uniform_->sampleUniform(scratch);
  return space_.configuration(scratch).pose;
}

Eigen::Isometry3d DeformationSampler::poseNear(const Eigen::Isometry3d& pose, double sigma,
                                               double sigma_angle) {
  Eigen::Isometry3d out = pose;
  for (int a = 0; a < 3; ++a)
    out.translation()[a] += rng_.gaussian(0.0, sigma);
  Eigen::Vector3d axis = gaussianVector();
  if (axis.norm() < 1e-12)
    axis = Eigen::Vector3d::UnitZ();
  out.linear() =
      Eigen::AngleAxisd(rng_.gaussian(0.0, sigma_angle), axis.normalized()) * pose.linear();
  return out;
}

bool DeformationSampler::sample(ob::State* state) {
  if (placements_left_ == 0 && !newDeformation())
    return false;
  --placements_left_;
  Configuration cfg;
  cfg.constraint = current_;
  ++ctx_.stats.placements_tried;
  const Bounds& bounds = ctx_.problem().bounds;
  // An end shape's placement: straddling a narrow point (u < 1/2, with a route), slid along its
  // own axis (1/2 <= u < 3/4), else uniform or bridged like any other shape.
  const double u = kind_ == Kind::kEndShape ? rng_.uniform01() : 1.0;
  const bool straddling = guide_ && u < 0.5, sliding = u >= 0.5 && u < 0.75;
  if (space_.anchored()) {
    cfg.pose = *ctx_.problem().anchor;
  } else if (laid_pose_) {
    // Close to where it was laid: the corridor fixed the pose together with the shape.
    cfg.pose = poseNear(*laid_pose_, laid_sigma_, laid_sigma_angle_);
    if (!bounds.contains(Eigen::Vector3d(cfg.pose.translation())))
      return false;
  } else if (straddling || sliding) {
    const std::optional<Eigen::Isometry3d> pose =
        straddling ? straddlingNarrowPoint() : slidAlongOwnAxis();
    if (!pose)
      return false;
    cfg.pose = *pose;
  } else if (rng_.uniform01() >= ctx_.settings().bridge_fraction) {
    cfg.pose = uniformPose(state);
  } else {
    // The bridge test: two colliding placements near each other whose midpoint is free lie
    // across a narrow passage. Open space (both ends free) and flat walls (the midpoint
    // collides too) mostly fail it, so these samples gather where uniform ones are rare.
    const Eigen::Isometry3d p1 = uniformPose(state);
    if (ctx_.collisionFree(current_shape_, p1))
      return false;
    // σ of a quarter of the pipe's length and 15°: wide enough for the two ends of a bridge to
    // land on opposite walls of a passage about as wide as the pipe is long over four.
    const Eigen::Isometry3d p2 = poseNear(p1, 0.25 * ctx_.lattice().length(), 15.0 * kDegree);
    if (ctx_.collisionFree(current_shape_, p2))
      return false;
    Configuration c1, c2;
    c1.constraint = c2.constraint = current_;
    c1.pose = p1;
    c2.pose = p2;
    cfg.pose = interpolate(c1, c2, 0.5).pose;
    if (!bounds.contains(Eigen::Vector3d(cfg.pose.translation())))
      return false;
  }
  space_.setState(cfg, state);
  const bool free = ctx_.collisionFree(current_shape_, cfg.pose);
  ctx_.stats.placements_free += free ? 1 : 0;
  ctx_.stats.placements_laid_free += free && laid_pose_ ? 1 : 0;
  return free;
}

bool DeformationSampler::sampleNear(ob::State* state, const ob::State* near, double distance) {
  for (int attempt = 0; attempt < 4; ++attempt) {
    uniform_->sampleUniformNear(state, near, distance);
    if (si_->isValid(state))
      return true;
  }
  return false;
}

}  // namespace defvol
