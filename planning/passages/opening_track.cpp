#include "planning/passages/opening_track.h"

#include <algorithm>
#include <cmath>

namespace defvol {

namespace {

/// The parameters (u, v) of the points nearest to each other on the lines p + u a and q + v b
/// (unit directions); for parallel lines, u = 0.
std::pair<double, double> nearestParameters(const Eigen::Vector3d& p, const Eigen::Vector3d& a,
                                            const Eigen::Vector3d& q, const Eigen::Vector3d& b) {
  const Eigen::Vector3d w = p - q;
  const double c = a.dot(b), d = a.dot(w), e = b.dot(w);
  const double den = 1.0 - c * c;
  if (den < 1e-9)
    return {0.0, e};
  return {(c * e - d) / den, (e - c * d) / den};
}

}  // namespace

std::vector<Eigen::Vector3d> filleted(const std::vector<Eigen::Vector3d>& corners, double radius,
                                      double spacing) {
  std::vector<Eigen::Vector3d> out{corners.front()};
  const auto push = [&](const Eigen::Vector3d& q) {
    if ((q - out.back()).norm() > 1e-9)
      out.push_back(q);
  };
  for (std::size_t i = 1; i + 1 < corners.size(); ++i) {
    const Eigen::Vector3d v = corners[i];
    const Eigen::Vector3d in = v - corners[i - 1], outward = corners[i + 1] - v;
    const Eigen::Vector3d a = in.normalized(), b = outward.normalized();
    const double turn = std::acos(std::clamp(a.dot(b), -1.0, 1.0));
    if (turn < 1e-6) {
      push(v);
      continue;
    }
    // The fillet touches both segments at `reach` from the corner.
    const double room = 0.5 * std::min(in.norm(), outward.norm());
    const double r = std::min(radius, room / std::tan(0.5 * turn));
    const double reach = r * std::tan(0.5 * turn);
    const Eigen::Vector3d start = v - reach * a;
    const Eigen::Vector3d towards = (b - a.dot(b) * a).normalized();  // in-plane, square to a
    const Eigen::Vector3d centre = start + r * towards;
    const int pieces = std::max(2, static_cast<int>(std::ceil(r * turn / spacing)));
    for (int k = 0; k <= pieces; ++k) {
      const double angle = turn * k / pieces;
      push(centre + r * (std::sin(angle) * a - std::cos(angle) * towards));
    }
  }
  push(corners.back());
  return out;
}

std::optional<Track> openingTrack(const Line& from, const Eigen::Vector3d& p,
                                  const Eigen::Vector3d& t, const Line& to, double radius,
                                  double before, double after, double pipe_length) {
  const auto [u1, v1] = nearestParameters(from.point, from.direction, p, t);
  const auto [u2, v2] = nearestParameters(to.point, to.direction, p, t);
  // The opening's axis is travelled from the start's line to the goal's.
  if (!(v1 < v2))
    return std::nullopt;
  const Eigen::Vector3d q1 = from.point + u1 * from.direction;
  const Eigen::Vector3d q2 = to.point + u2 * to.direction;
  std::vector<Eigen::Vector3d> corners{q1 - before * from.direction, q1, p + v1 * t, p + v2 * t, q2,
                                       q2 + after * to.direction};
  // Lines that meet the axis share their corner with it; so do lines that nearly meet it (a
  // corridor's axis a millimetre off the start's line made a corner a millimetre long, and
  // the fillets on either side of so short a piece have no room: the track turned square).
  const double merge = 0.05 * pipe_length;
  std::vector<Eigen::Vector3d> distinct{corners.front()};
  for (std::size_t i = 1; i < corners.size(); ++i) {
    if ((corners[i] - distinct.back()).norm() > merge)
      distinct.push_back(corners[i]);
    else if (i + 1 == corners.size())
      distinct.back() = corners[i];
    else if (distinct.size() > 1)
      distinct.back() = 0.5 * (distinct.back() + corners[i]);
  }
  if (distinct.size() < 2)
    return std::nullopt;
  return Track{Corridor(filleted(distinct, radius, 0.02 * pipe_length)), 0.0, pipe_length};
}

}  // namespace defvol
