#include "planning/passages/taut_way.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace defvol {

namespace {

using Points = std::vector<Eigen::Vector3d>;

/// The points with consecutive repeats dropped.
Points distinct(const Eigen::MatrixX3d& m) {
  Points out;
  for (Eigen::Index i = 0; i < m.rows(); ++i) {
    const Eigen::Vector3d p = m.row(i).transpose();
    if (out.empty() || (p - out.back()).norm() > 1e-9)
      out.push_back(p);
  }
  return out;
}

/// Corners cut while the triangle a cut sweeps is free, pass after pass until none is: the
/// taut way's corners are where the way bends round an obstacle.
void cutCorners(Points& p, const ClearanceField& clearance, double keep) {
  for (bool cut = true; cut && p.size() > 2;) {
    cut = false;
    for (std::size_t i = 1; i + 1 < p.size();) {
      if (triangleFree(clearance, p[i - 1], p[i], p[i + 1], keep)) {
        p.erase(p.begin() + static_cast<std::ptrdiff_t>(i));
        cut = true;
      } else {
        ++i;
      }
    }
  }
}

/// Each segment split into equal pieces at most `spacing` long: the corners stay where they
/// are (a chord across one would come closer to the obstacle it bends round).
Points resampled(const Points& p, double spacing) {
  Points out{p.front()};
  for (std::size_t i = 1; i < p.size(); ++i) {
    const double length = (p[i] - p[i - 1]).norm();
    const int pieces = std::max(1, static_cast<int>(std::ceil(length / spacing)));
    for (int k = 1; k <= pieces; ++k)
      out.push_back(p[i - 1] + (p[i] - p[i - 1]) * (static_cast<double>(k) / pieces));
  }
  return out;
}

/// The unit direction in which the clearance grows fastest at p (central differences over h),
/// or zero where it is flat.
Eigen::Vector3d uphill(const ClearanceField& clearance, const Eigen::Vector3d& p, double h) {
  Eigen::Vector3d g;
  for (int a = 0; a < 3; ++a) {
    const Eigen::Vector3d e = h * Eigen::Vector3d::Unit(a);
    g[a] = clearance(p + e) - clearance(p - e);
  }
  const double n = g.norm();
  return n > 0.0 ? Eigen::Vector3d(g / n) : Eigen::Vector3d::Zero();
}

/// One sweep, point by point: towards the neighbours' middle, and out towards `want` from the
/// obstacles, by at most half of `keep` (the triangles the move sweeps stay small enough to
/// certify), where the sweep is free; else by half as much; else not.
void smoothSweep(Points& p, const ClearanceField& clearance, const TautSettings& s) {
  for (std::size_t i = 1; i + 1 < p.size(); ++i) {
    const double room = clearance(p[i]);
    Eigen::Vector3d move = 0.5 * (0.5 * (p[i - 1] + p[i + 1]) - p[i]);
    if (room < s.want)
      move += 0.5 * (s.want - room) * uphill(clearance, p[i], 0.25 * s.keep);
    const double cap = 0.5 * s.keep;
    if (move.norm() > cap)
      move *= cap / move.norm();
    for (int halving = 0; halving < 2; ++halving, move *= 0.5) {
      const Eigen::Vector3d q = p[i] + move;
      if (triangleFree(clearance, p[i - 1], p[i], q, s.keep) &&
          triangleFree(clearance, p[i], p[i + 1], q, s.keep)) {
        p[i] = q;
        break;
      }
    }
  }
}

}  // namespace

bool triangleFree(const ClearanceField& clearance, const Eigen::Vector3d& a,
                  const Eigen::Vector3d& b, const Eigen::Vector3d& c, double keep, int depth) {
  const Eigen::Vector3d q = (a + b + c) / 3.0;
  const double reach = std::max({(a - q).norm(), (b - q).norm(), (c - q).norm()});
  const double room = clearance(q) - keep;
  if (room >= reach)
    return true;
  if (room < 0.0 || depth == 0)
    return false;
  const Eigen::Vector3d ab = 0.5 * (a + b), bc = 0.5 * (b + c), ca = 0.5 * (c + a);
  return triangleFree(clearance, a, ab, ca, keep, depth - 1) &&
         triangleFree(clearance, ab, b, bc, keep, depth - 1) &&
         triangleFree(clearance, ca, bc, c, keep, depth - 1) &&
         triangleFree(clearance, ab, bc, ca, keep, depth - 1);
}

Eigen::MatrixX3d pullTaut(const Eigen::MatrixX3d& points, const ClearanceField& clearance,
                          const TautSettings& settings) {
  Points p = distinct(points);
  if (p.size() == 1)
    p.push_back(p.front());
  // Cut on a dense way: a corner of a coarse one may not be cut whole (its triangle holds the
  // obstacle) where a string pulled round it would cut most of it.
  p = resampled(p, settings.spacing);
  cutCorners(p, clearance, settings.keep);
  p = resampled(p, settings.spacing);
  for (int sweep = 0; sweep < settings.smoothing; ++sweep)
    smoothSweep(p, clearance, settings);
  Eigen::MatrixX3d out(static_cast<Eigen::Index>(p.size()), 3);
  for (std::size_t i = 0; i < p.size(); ++i)
    out.row(static_cast<Eigen::Index>(i)) = p[i].transpose();
  return out;
}

}  // namespace defvol
