#pragma once
// A bounding-volume tree over a triangle mesh, for the distance from a small convex hull (a cell,
// a point) to the nearest triangle by branch and bound: the tree is walked nearer box first, a
// box no nearer than the best distance so far is skipped, and only triangles whose box could
// hold a nearer point get an exact distance (gjk.h). A query near a dense mesh then measures a
// handful of triangles, where gathering every triangle within the query's radius measured
// thousands (a cell inside a 42 700-triangle coil, with a 0.25 m cap, took a second).
// Immutable once built: worlds on several threads share one.
#include <Eigen/Core>
#include <vector>

#include "geometry/gjk.h"
#include "geometry/triangle_mesh.h"

namespace defvol {

class TriangleBvh {
 public:
  /// The mesh's triangles as given (already scaled and posed into the world).
  explicit TriangleBvh(const TriangleMesh& mesh);

  struct Nearest {
    double distance;  ///< the smallest distance to a triangle, if below the bound; else the bound
    bool overlap;     ///< a triangle touches or cuts the hull (then distance is 0)
  };
  /// The hull's distance to the nearest triangle when it is below `bound` [m]: exactly the
  /// smallest hullDistance over all triangles, whatever the bound, as long as it is below it
  /// (so nearest(h, b).distance <= m exactly when nearest(h, ∞).distance <= m, for m < b).
  Nearest nearest(PointSet hull, double bound) const;

  int triangles() const { return static_cast<int>(corners_.size() / 3); }

 private:
  struct Node {
    Eigen::Vector3d lo, hi;
    int first;        ///< leaf: its first triangle; inner: its first child
    int count;        ///< leaf: its triangles; inner: 0
    int second = -1;  ///< inner: its second child
  };
  int build(int first, int count, int depth);

  std::vector<Eigen::Vector3d> corners_;  ///< 3 per triangle, in the tree's order
  std::vector<Eigen::Vector3d> lo_, hi_;  ///< per triangle, its box
  std::vector<int> order_;                ///< triangle indices as the leaves hold them
  std::vector<Node> nodes_;               ///< nodes_[0] is the root
};

}  // namespace defvol
