#include "geometry/triangle_bvh.h"

#include <algorithm>
#include <cmath>

namespace defvol {

namespace {

constexpr int kLeafSize = 4;

/// The distance between two axis-aligned boxes: a lower bound of the distance between anything
/// inside them.
double boxDistance(const Eigen::Vector3d& alo, const Eigen::Vector3d& ahi,
                   const Eigen::Vector3d& blo, const Eigen::Vector3d& bhi) {
  double d2 = 0.0;
  for (int k = 0; k < 3; ++k) {
    const double gap = std::max({alo[k] - bhi[k], blo[k] - ahi[k], 0.0});
    d2 += gap * gap;
  }
  return std::sqrt(d2);
}

}  // namespace

TriangleBvh::TriangleBvh(const TriangleMesh& mesh) {
  const int n = static_cast<int>(mesh.F.rows());
  std::vector<Eigen::Vector3d> corners(3 * static_cast<size_t>(n));
  lo_.resize(n);
  hi_.resize(n);
  order_.resize(n);
  for (int f = 0; f < n; ++f) {
    for (int k = 0; k < 3; ++k)
      corners[3 * f + k] = mesh.V.row(mesh.F(f, k)).transpose();
    lo_[f] = corners[3 * f].cwiseMin(corners[3 * f + 1]).cwiseMin(corners[3 * f + 2]);
    hi_[f] = corners[3 * f].cwiseMax(corners[3 * f + 1]).cwiseMax(corners[3 * f + 2]);
    order_[f] = f;
  }
  if (n > 0) {
    nodes_.reserve(2 * static_cast<size_t>(n) / kLeafSize + 1);
    build(0, n, 0);
  }
  // The leaves' triangles contiguous, in the tree's order: a leaf's corners are one run.
  corners_.resize(corners.size());
  std::vector<Eigen::Vector3d> lo(n), hi(n);
  for (int i = 0; i < n; ++i) {
    const int f = order_[i];
    for (int k = 0; k < 3; ++k)
      corners_[3 * i + k] = corners[3 * f + k];
    lo[i] = lo_[f];
    hi[i] = hi_[f];
  }
  lo_ = std::move(lo);
  hi_ = std::move(hi);
}

int TriangleBvh::build(int first, int count, int depth) {
  Eigen::Vector3d lo = lo_[order_[first]], hi = hi_[order_[first]];
  for (int i = first + 1; i < first + count; ++i) {
    lo = lo.cwiseMin(lo_[order_[i]]);
    hi = hi.cwiseMax(hi_[order_[i]]);
  }
  const int index = static_cast<int>(nodes_.size());
  nodes_.push_back(Node{lo, hi, first, count});
  if (count <= kLeafSize || depth > 60)
    return index;
  // Split at the median of the box centres along the box's longest axis (ties by index, so the
  // tree is the same on every machine).
  int axis = 0;
  (hi - lo).maxCoeff(&axis);
  const auto centre = [&](int f) { return lo_[f][axis] + hi_[f][axis]; };
  const int half = count / 2;
  std::nth_element(order_.begin() + first, order_.begin() + first + half,
                   order_.begin() + first + count, [&](int a, int b) {
                     const double ca = centre(a), cb = centre(b);
                     return ca < cb || (ca == cb && a < b);
                   });
  const int left = build(first, half, depth + 1);
  const int right = build(first + half, count - half, depth + 1);
  nodes_[index].first = left;
  nodes_[index].count = 0;
  nodes_[index].second = right;
  return index;
}

TriangleBvh::Nearest TriangleBvh::nearest(PointSet hull, double bound) const {
  Nearest best{bound, false};
  if (nodes_.empty())
    return best;
  Eigen::Vector3d lo = hull.points[0], hi = hull.points[0];
  for (int i = 1; i < hull.n; ++i) {
    lo = lo.cwiseMin(hull.points[i]);
    hi = hi.cwiseMax(hull.points[i]);
  }
  // Depth-first, the nearer child first; a box is skipped when it cannot beat the best, which
  // leaves the smallest distance (below the bound) exactly as a scan of every triangle finds it.
  int stack[128];
  int top = 0;
  stack[top++] = 0;
  while (top > 0) {
    const Node& node = nodes_[stack[--top]];
    if (boxDistance(lo, hi, node.lo, node.hi) >= best.distance)
      continue;
    if (node.count > 0) {
      for (int i = node.first; i < node.first + node.count; ++i) {
        if (boxDistance(lo, hi, lo_[i], hi_[i]) >= best.distance)
          continue;
        bool overlap = false;
        const double d = hullDistance(hull, PointSet{&corners_[3 * i], 3}, &overlap);
        if (overlap)
          return {0.0, true};
        if (d < best.distance)
          best.distance = d;
      }
      continue;
    }
    const Node& a = nodes_[node.first];
    const Node& b = nodes_[node.second];
    const double da = boxDistance(lo, hi, a.lo, a.hi), db = boxDistance(lo, hi, b.lo, b.hi);
    // Pushed far first, so the near one is walked first.
    stack[top++] = da <= db ? node.second : node.first;
    stack[top++] = da <= db ? node.first : node.second;
  }
  return best;
}

}  // namespace defvol
