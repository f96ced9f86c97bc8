#include "planning/samplers/corridor_laying.h"

#include <algorithm>
#include <cmath>

#include "core/units.h"
#include "planning/corridor/opening_axis.h"
#include "planning/corridor/pipe_laying.h"

namespace defvol {

CorridorLaying::CorridorLaying(const CorridorGuide& guide, const PlanningContext& ctx,
                               SamplingDraws& draws, const Eigen::Vector3d& wide_axis)
    : guide_(guide), ctx_(ctx), draws_(draws), wide_axis_(wide_axis) {}

std::optional<LaidDeformation> CorridorLaying::lay() {
  return guide_.anchored ? alongFaceBCorridor() : alongCorridor();
}

const CorridorGuide::Route& CorridorLaying::randomRoute() {
  const auto n = static_cast<int>(guide_.routes.size());
  return guide_.routes[static_cast<size_t>(n == 1 ? 0 : draws_.rng().uniformInt(0, n - 1))];
}

double CorridorLaying::randomArc(const Corridor& corridor) {
  if (ctx_.settings().narrow_laying && draws_.rng().uniform01() < 0.5)
    return draws_.narrowArc(corridor);
  return draws_.rng().uniformReal(0.0, corridor.length());
}

std::pair<double, double> CorridorLaying::noiseFor(double room) const {
  // The room beyond what the section needs is how far the pipe may stray from the route; a
  // third of it keeps most samples inside, and the open workspace caps it at the old 5 % of L
  // and 10°.
  const double L = ctx_.lattice().length();
  if (!ctx_.settings().narrow_laying)
    return {0.05 * L, 10.0 * kDegree};
  const double slack = std::max(0.0, room - guide_.min_clearance);
  const double sigma = std::clamp(0.3 * slack, 0.002, 0.05 * L);
  const double sigma_angle = std::clamp(std::atan2(slack, 0.25 * L), 1.0 * kDegree, 10.0 * kDegree);
  return {sigma, sigma_angle};
}

std::optional<LaidDeformation> CorridorLaying::alongCorridor() {
  // Where the pipe lies and which way round; then each end is moved and turned a little, so
  // the samples cover the corridor's section and not only its centre line (a pipe rounding a
  // corner has its ends towards the outer walls), by as much as the room there allows.
  ompl::RNG& rng = draws_.rng();
  const CorridorGuide::Route& route = randomRoute();
  const Corridor& corridor = route.corridor;
  const double length = ctx_.lattice().length();
  const double s = randomArc(corridor);
  const bool forward = route.direction > 0 || (route.direction == 0 && rng.uniform01() < 0.5);
  PipeEnds ends = layAlong(corridor, s, length, forward);
  const auto [sigma_a, angle_a] =
      noiseFor(corridor.room(forward ? s - 0.5 * length : s + 0.5 * length));
  const auto [sigma_b, angle_b] =
      noiseFor(corridor.room(forward ? s + 0.5 * length : s - 0.5 * length));
  const auto [sigma_mid, angle_mid] = noiseFor(corridor.room(s));
  for (int a = 0; a < 3; ++a) {
    ends.a[a] += rng.gaussian(0.0, sigma_a);
    ends.b[a] += rng.gaussian(0.0, sigma_b);
  }
  ends.axis_a = draws_.turned(ends.axis_a, angle_a);
  ends.axis_b = draws_.turned(ends.axis_b, angle_b);
  LaidDeformation laid;
  laid.sigma = std::min(0.02 * length, sigma_mid);
  laid.sigma_angle = std::min(3.0 * kDegree, angle_mid);
  const Eigen::Vector3d wide = configurationOf(ends, 0.0).pose.linear() * wide_axis_;
  laid.configuration =
      configurationOf(ends, rollAt(route, s, ends.axis_a.normalized(), wide, angle_mid));
  const Bounds& bounds = ctx_.problem().bounds;
  const Configuration& cfg = laid.configuration;
  if (!bounds.contains(cfg.constraint) || !bounds.contains(Eigen::Vector3d(cfg.pose.translation())))
    return std::nullopt;
  return laid;
}

std::optional<LaidDeformation> CorridorLaying::alongFaceBCorridor() {
  // Face B on its route, its outward axis along the way B travels there (or against it, as at
  // the start and the goal); the rest of the cable is the physics' business.
  ompl::RNG& rng = draws_.rng();
  const CorridorGuide::Route& route = randomRoute();
  const Corridor& corridor = route.corridor;
  const double s = randomArc(corridor);
  const auto [sigma, sigma_angle] = noiseFor(corridor.room(s));
  Eigen::Vector3d b = corridor.at(s);
  for (int a = 0; a < 3; ++a)
    b[a] += rng.gaussian(0.0, sigma);
  const double h = 2.0 * ctx_.lattice().spacing()[0];
  const bool along = route.direction > 0 || (route.direction == 0 && rng.uniform01() < 0.5);
  const Eigen::Vector3d axis =
      draws_.turned((along ? 1.0 : -1.0) * corridor.tangent(s, h), sigma_angle).normalized();
  const Eigen::Isometry3d& anchor = *ctx_.problem().anchor;
  const Eigen::Vector3d centre = anchor.inverse() * b;
  LaidDeformation laid;
  laid.configuration.pose = anchor;
  laid.configuration.constraint =
      PipeConstraint::pointing(centre, anchor.linear().transpose() * axis);
  if (!ctx_.problem().bounds.contains(laid.configuration.constraint))
    return std::nullopt;
  return laid;
}

double CorridorLaying::rollAt(const CorridorGuide::Route& route, double s, const Eigen::Vector3d& x,
                              const Eigen::Vector3d& wide, double sigma_angle) {
  ompl::RNG& rng = draws_.rng();
  const Eigen::Vector3d* across = route.acrossAt(s);
  if (!across)
    return rng.uniformReal(-kPi, kPi);
  const double flip = rng.uniform01() < 0.5 ? kPi : 0.0;
  return rollOnto(x, wide, *across) + flip + rng.gaussian(0.0, sigma_angle);
}

}  // namespace defvol
