#include "planning/passages/free_space_probe.h"

#include <algorithm>
#include <cmath>

#include "core/units.h"

namespace defvol {

namespace {

/// The chord and the sagitta of an arc of length L and curvature κ.
double chordOf(double kappa, double L) {
  return kappa > 0.0 ? 2.0 * std::sin(0.5 * kappa * L) / kappa : L;
}
double sagittaOf(double kappa, double L) {
  return kappa > 0.0 ? (1.0 - std::cos(0.5 * kappa * L)) / kappa : 0.0;
}

}  // namespace

double reachFrom(CollisionWorld& world, const Eigen::Vector3d& p, const Eigen::Vector3d& d,
                 double cap) {
  const double touch = 1e-4 * cap;
  double s = 0.0;
  for (int i = 0; i < 64 && s < cap; ++i) {
    const double room = world.pointClearance(p + s * d, cap);
    if (room < touch)
      break;
    s += room;
  }
  return std::min(s, cap);
}

Opening measureOpening(CollisionWorld& world, const Eigen::Vector3d& p, const Eigen::Vector3d& t,
                       double cap) {
  // The short axis is where the width through p is least: a sharp minimum for a slot (the
  // width grows as 1/cos away from it), found on 36 directions over half a turn and refined by
  // golden section to a hundredth of a degree; the long axis is square to it.
  const Eigen::Vector3d u = t.unitOrthogonal(), w = t.cross(u);
  const auto direction = [&](double a) {
    return Eigen::Vector3d(std::cos(a) * u + std::sin(a) * w);
  };
  const auto width = [&](double a) {
    const Eigen::Vector3d d = direction(a);
    return reachFrom(world, p, d, cap) + reachFrom(world, p, -d, cap);
  };
  constexpr int kDirections = 36;
  double best = 0.0, least = width(0.0);
  for (int k = 1; k < kDirections; ++k) {
    const double a = kPi * k / kDirections;
    if (const double wa = width(a); wa < least) {
      least = wa;
      best = a;
    }
  }
  constexpr double kGolden = 0.6180339887498949;
  constexpr double kTolerance = 0.01 * kDegree;
  double lo = best - kPi / kDirections, hi = best + kPi / kDirections;
  while (hi - lo > kTolerance) {
    const double a = hi - kGolden * (hi - lo), b = lo + kGolden * (hi - lo);
    if (width(a) < width(b))
      hi = b;
    else
      lo = a;
  }
  const Eigen::Vector3d short_axis = direction(0.5 * (lo + hi));
  Opening o;
  o.long_axis = t.cross(short_axis).normalized();
  const double up = reachFrom(world, p, short_axis, cap),
               down = reachFrom(world, p, -short_axis, cap);
  const double right = reachFrom(world, p, o.long_axis, cap),
               left = reachFrom(world, p, -o.long_axis, cap);
  o.width = right + left;
  o.height = up + down;
  o.centre = p + 0.5 * (right - left) * o.long_axis + 0.5 * (up - down) * short_axis;
  return o;
}

Eigen::Vector3d roomiestNormal(CollisionWorld& world, const ArcTrack& arc, double length,
                               double touch) {
  // Walked, not sampled: a circle that leaves a closed building through its roof has its points
  // far from any wall. Each step is the clearance beyond `touch`, at least half a percent of the
  // length (no wall of a building is that thin).
  constexpr int kNormals = 36;
  const auto walk = [&](const ArcTrack& c, double side, double& least) {
    double s = 0.0;
    for (int i = 0; i < 256 && s < length; ++i) {
      const double room = world.pointClearance(c.at(side * s), length);
      least = std::min(least, room);
      if (room < touch)
        break;
      s += std::max(room - touch, 5e-3 * length);
    }
    return std::min(s, length);
  };
  const Eigen::Vector3d u = arc.t.unitOrthogonal(), w = arc.t.cross(u);
  Eigen::Vector3d best = arc.n;
  double farthest = -1.0, clearest = -1.0;
  for (int k = 0; k < kNormals; ++k) {
    const double a = 2.0 * kPi * k / kNormals;
    ArcTrack candidate = arc;
    candidate.n = std::cos(a) * u + std::sin(a) * w;
    double least = length;
    // To a hundredth of the length: a shorter walk by round-off is not a worse plane.
    const double reach = std::round(
        100.0 * std::min(walk(candidate, 1.0, least), walk(candidate, -1.0, least)) / length);
    if (reach > farthest || (reach == farthest && least > clearest)) {
      farthest = reach;
      clearest = least;
      best = candidate.n;
    }
  }
  return best;
}

std::optional<std::pair<double, double>> fittingCurvatures(double L, double width, double height,
                                                           double kappa_max) {
  const double top = std::min(kappa_max, kPi / L);
  // The least curvature whose chord fits, and the greatest whose sagitta does, by bisection.
  const auto bisect = [&](auto fits_below) {
    double lo = 0.0, hi = top;
    for (int i = 0; i < 50; ++i) {
      const double mid = 0.5 * (lo + hi);
      (fits_below(mid) ? hi : lo) = mid;
    }
    return hi;
  };
  if (chordOf(top, L) > width || height < 0.0)
    return std::nullopt;
  const double lo =
      chordOf(0.0, L) <= width ? 0.0 : bisect([&](double k) { return chordOf(k, L) <= width; });
  const double hi = sagittaOf(top, L) <= height
                        ? top
                        : bisect([&](double k) { return sagittaOf(k, L) > height; });
  if (lo > hi)
    return std::nullopt;
  return std::make_pair(lo, hi);
}

}  // namespace defvol
