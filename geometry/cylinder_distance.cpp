#include "geometry/cylinder_distance.h"

#include <Eigen/LU>
#include <algorithm>
#include <array>
#include <cassert>
#include <cmath>

namespace defvol {

namespace {

/// A point of the Minkowski difference hull − cylinder, with the two points it came from.
struct Vertex {
  Eigen::Vector3d w, a, b;  // w = a − b
};

/// The cylinder's farthest point along u (one of them where u is parallel or normal to the axis).
Eigen::Vector3d cylinderSupport(const Eigen::Vector3d& u, double r, double h) {
  const double rho = std::hypot(u.x(), u.y());
  Eigen::Vector3d s(0.0, 0.0, u.z() >= 0.0 ? h : -h);
  if (rho > 0.0)
    s.head<2>() = r * u.head<2>() / rho;
  return s;
}

Eigen::Vector3d hullSupport(const Eigen::Matrix<double, Eigen::Dynamic, 3>& P,
                            const Eigen::Vector3d& u) {
  Eigen::Index best = 0;
  (P * u).maxCoeff(&best);
  return P.row(best).transpose();
}

/// The point of conv(simplex) nearest the origin, as weights on the simplex's first n vertices
/// (zero off the face it lies on). It is the projection onto the affine hull of some face with
/// all weights positive; each such projection lies in the hull, so the nearest of them is the
/// one. A vertex always qualifies, so there is always an answer.
std::array<double, 4> nearestWeights(const std::array<Vertex, 4>& s, int n) {
  std::array<double, 4> best{};
  best[n - 1] = 1.0;
  double best_norm = s[n - 1].w.squaredNorm();
  // The newest vertex is on the nearest face (it lies beyond the previous nearest point), so
  // only the faces through it are tried.
  const Eigen::Vector3d& y0 = s[n - 1].w;
  for (int mask = 1; mask < (1 << (n - 1)); ++mask) {
    std::array<int, 3> idx{};
    int m = 0;
    for (int i = 0; i + 1 < n; ++i)
      if (mask & (1 << i))
        idx[m++] = i;
    // Weights mu on the edges from y0, by the normal equations G mu = -E^T y0 (m <= 3).
    Eigen::Matrix3d G = Eigen::Matrix3d::Identity();
    Eigen::Vector3d rhs = Eigen::Vector3d::Zero();
    std::array<Eigen::Vector3d, 3> e;
    for (int k = 0; k < m; ++k)
      e[k] = s[idx[k]].w - y0;
    for (int k = 0; k < m; ++k) {
      rhs[k] = -e[k].dot(y0);
      for (int l = 0; l < m; ++l)
        G(k, l) = e[k].dot(e[l]);
    }
    const double scale = G.diagonal().head(m).maxCoeff();
    const Eigen::FullPivLU<Eigen::Matrix3d> lu(G);
    if (std::abs(lu.determinant()) <= 1e-12 * std::pow(scale, m))
      continue;  // a degenerate face: its smaller faces cover it
    const Eigen::Vector3d mu = lu.solve(rhs);
    const double mu0 = 1.0 - mu.head(m).sum();
    if (mu0 <= 0.0 || (mu.head(m).array() <= 0.0).any())
      continue;
    Eigen::Vector3d point = y0;
    for (int k = 0; k < m; ++k)
      point += mu[k] * e[k];
    if (point.squaredNorm() < best_norm) {
      best_norm = point.squaredNorm();
      best = {};
      best[n - 1] = mu0;
      for (int k = 0; k < m; ++k)
        best[idx[k]] = mu[k];
    }
  }
  return best;
}

}  // namespace

double pointCylinderDistance(const Eigen::Vector3d& p, double radius, double half_height) {
  const double radial = std::max(std::hypot(p.x(), p.y()) - radius, 0.0);
  const double axial = std::max(std::abs(p.z()) - half_height, 0.0);
  return std::hypot(radial, axial);
}

CylinderDistance hullCylinderDistance(const Eigen::Matrix<double, Eigen::Dynamic, 3>& P,
                                      double radius, double half_height) {
  assert(P.rows() > 0 && radius > 0.0 && half_height > 0.0);
  constexpr int kMaxIterations = 200;
  constexpr double kTolerance = 1e-12;  // [m], absolute, plus as much relative
  std::array<Vertex, 4> simplex;
  int n = 1;
  simplex[0].a = P.row(0).transpose();
  simplex[0].b = Eigen::Vector3d(0.0, 0.0, 0.0);
  simplex[0].w = simplex[0].a - simplex[0].b;
  Eigen::Vector3d v = simplex[0].w;
  CylinderDistance out;
  double lower = -INFINITY;
  for (int iteration = 0; iteration < kMaxIterations; ++iteration) {
    const double norm = v.norm();
    if (norm <= kTolerance) {
      out.overlap = true;
      break;
    }
    // The support point against v bounds every point of the difference from below along v.
    Vertex x;
    x.a = hullSupport(P, -v);
    x.b = cylinderSupport(v, radius, half_height);
    x.w = x.a - x.b;
    lower = std::max(lower, v.dot(x.w) / norm);
    if (norm - lower <= kTolerance * (1.0 + norm))
      break;
    // Replace the simplex by the face of (simplex + x) nearest the origin.
    simplex[n++] = x;
    const std::array<double, 4> lambda = nearestWeights(simplex, n);
    std::array<Vertex, 4> kept;
    int k = 0;
    Eigen::Vector3d next = Eigen::Vector3d::Zero();
    for (int i = 0; i < n; ++i) {
      if (lambda[i] <= 0.0)
        continue;
      next += lambda[i] * simplex[i].w;
      kept[k++] = simplex[i];
    }
    if (next.norm() >= norm)
      break;  // no progress: rounding at the bottom; the bounds stand
    simplex = kept;
    n = k;
    v = next;
    if (n == 4) {  // a full tetrahedron around the nearest point: the origin is inside
      out.overlap = true;
      break;
    }
  }
  if (out.overlap || lower <= 0.0) {
    out.overlap = true;
    out.distance = 0.0;
    return out;
  }
  // Witnesses from the last simplex (recomputed: v is their difference).
  const std::array<double, 4> lambda = nearestWeights(simplex, n);
  for (int i = 0; i < n; ++i) {
    out.on_hull += lambda[i] * simplex[i].a;
    out.on_cylinder += lambda[i] * simplex[i].b;
  }
  out.distance = lower;
  return out;
}

}  // namespace defvol
