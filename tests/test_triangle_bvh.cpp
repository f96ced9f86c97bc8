// Distances from cells to triangle meshes: GJK between point sets against an independent
// reference (triangle pairs measured by closest points of segments and faces), the tree's
// branch and bound against measuring every triangle, and the collision world's mesh queries
// against each other (inCollision(m) exactly when clearance <= m) on a dense mesh.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "geometry/collision_world.h"
#include "geometry/gjk.h"
#include "geometry/triangle_bvh.h"
#include "tests/unit_cell_lattice.h"

namespace defvol {
namespace {

using Eigen::Vector3d;

// --- An independent reference: the distance between two triangles is the smallest of the six
// vertex-to-triangle and the nine edge-to-edge distances, each from its own closed form. ---

double pointSegment(const Vector3d& p, const Vector3d& a, const Vector3d& b) {
  const Vector3d ab = b - a;
  const double len2 = ab.squaredNorm();
  const double t = len2 > 0.0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return (a + t * ab - p).norm();
}

double pointTriangle(const Vector3d& p, const Vector3d& a, const Vector3d& b, const Vector3d& c) {
  const Vector3d n = (b - a).cross(c - a);
  if (n.squaredNorm() > 0.0) {
    const Vector3d u = n.normalized();
    const Vector3d q = p - u * u.dot(p - a);  // projection onto the plane
    const double s1 = (b - a).cross(q - a).dot(n), s2 = (c - b).cross(q - b).dot(n),
                 s3 = (a - c).cross(q - c).dot(n);
    if (s1 >= 0.0 && s2 >= 0.0 && s3 >= 0.0)
      return std::abs(u.dot(p - a));
  }
  return std::min({pointSegment(p, a, b), pointSegment(p, b, c), pointSegment(p, c, a)});
}

// Segments p0p1 and q0q1 (Ericson, Real-Time Collision Detection, 5.1.9), by a fine search of
// the parameter of one and the closed form of the other: slow, and independent of GJK.
double segmentSegment(const Vector3d& p0, const Vector3d& p1, const Vector3d& q0,
                      const Vector3d& q1) {
  const Vector3d d1 = p1 - p0, d2 = q1 - q0, r = p0 - q0;
  const double a = d1.squaredNorm(), e = d2.squaredNorm(), f = d2.dot(r);
  double s = 0.0, t = 0.0;
  if (a <= 1e-300 && e <= 1e-300)
    return r.norm();
  if (a <= 1e-300) {
    t = std::clamp(f / e, 0.0, 1.0);
  } else {
    const double c = d1.dot(r);
    if (e <= 1e-300) {
      s = std::clamp(-c / a, 0.0, 1.0);
    } else {
      const double b = d1.dot(d2), denom = a * e - b * b;
      s = denom > 0.0 ? std::clamp((b * f - c * e) / denom, 0.0, 1.0) : 0.0;
      t = (b * s + f) / e;
      if (t < 0.0) {
        t = 0.0;
        s = std::clamp(-c / a, 0.0, 1.0);
      } else if (t > 1.0) {
        t = 1.0;
        s = std::clamp((b - c) / a, 0.0, 1.0);
      }
    }
  }
  return ((p0 + s * d1) - (q0 + t * d2)).norm();
}

double triangleTriangle(const std::array<Vector3d, 3>& x, const std::array<Vector3d, 3>& y) {
  double d = std::numeric_limits<double>::infinity();
  for (int i = 0; i < 3; ++i) {
    d = std::min(d, pointTriangle(x[i], y[0], y[1], y[2]));
    d = std::min(d, pointTriangle(y[i], x[0], x[1], x[2]));
    for (int j = 0; j < 3; ++j)
      d = std::min(d, segmentSegment(x[i], x[(i + 1) % 3], y[j], y[(j + 1) % 3]));
  }
  return d;
}

// Two disjoint hulls are nearest on their boundaries, which triangles of their points cover.
double referenceDistance(const CellHull& cell, const std::array<Vector3d, 3>& tri) {
  double d = std::numeric_limits<double>::infinity();
  for (int i = 0; i < 8; ++i)
    for (int j = i + 1; j < 8; ++j)
      for (int k = j + 1; k < 8; ++k)
        d = std::min(d, triangleTriangle({cell[i], cell[j], cell[k]}, tri));
  return d;
}

// A sheared, turned box of about 0.1 m around c, as a deformed lattice cell is.
CellHull randomCell(std::mt19937& rng, const Vector3d& c) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const Eigen::Matrix3d R =
      Eigen::AngleAxisd(3.0 * u(rng), Vector3d(u(rng), u(rng), u(rng)).normalized())
          .toRotationMatrix();
  CellHull h;
  for (int n = 0; n < 8; ++n) {
    const Vector3d corner((n & 1 ? 0.05 : -0.05) + 0.01 * u(rng),
                          (n & 2 ? 0.03 : -0.03) + 0.01 * u(rng),
                          (n & 4 ? 0.02 : -0.02) + 0.01 * u(rng));
    h[n] = c + R * corner;
  }
  return h;
}

TEST(Gjk, HullToTriangleDistanceMatchesTheTrianglePairReference) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0), gap(1e-4, 0.2);
  int measured = 0;
  for (int trial = 0; trial < 400; ++trial) {
    const CellHull cell = randomCell(rng, Vector3d::Zero());
    // A triangle wholly beyond a plane the cell is behind: disjoint by construction.
    const Vector3d n = Vector3d(u(rng), u(rng), u(rng)).normalized();
    double reach = -1e9;
    for (const Vector3d& p : cell)
      reach = std::max(reach, n.dot(p));
    std::array<Vector3d, 3> tri;
    for (Vector3d& p : tri) {
      Vector3d q = 0.15 * Vector3d(u(rng), u(rng), u(rng));
      q += n * (reach + gap(rng) - n.dot(q));
      p = q + n * 0.05 * std::abs(u(rng));
    }
    bool overlap = true;
    const double d = hullDistance({cell.data(), 8}, {tri.data(), 3}, &overlap);
    EXPECT_FALSE(overlap) << "trial " << trial;
    // The reference is exact; GJK stops within a relative 1e-10.
    EXPECT_NEAR(d, referenceDistance(cell, tri), 1e-9) << "trial " << trial;
    ++measured;
  }
  EXPECT_EQ(measured, 400);
}

TEST(Gjk, OverlapIsReportedAsZero) {
  std::mt19937 rng(3);
  const CellHull cell = randomCell(rng, Vector3d::Zero());
  // Through the cell's centre: a triangle that cuts it, and one wholly inside it.
  const std::array<Vector3d, 3> cutting = {Vector3d(-1, -1, 0), Vector3d(1, -1, 0),
                                           Vector3d(0, 1, 0)};
  const std::array<Vector3d, 3> inside = {Vector3d(0.001, 0, 0), Vector3d(0, 0.001, 0),
                                          Vector3d(0, 0, 0.001)};
  for (const auto& tri : {cutting, inside}) {
    bool overlap = false;
    EXPECT_EQ(hullDistance({cell.data(), 8}, {tri.data(), 3}, &overlap), 0.0);
    EXPECT_TRUE(overlap);
  }
}

// A closed, dense surface: a torus of 2·n·m triangles (a coil's turn), tube radius r about a
// circle of radius R in the x–y plane.
TriangleMesh torus(double R, double r, int n, int m) {
  TriangleMesh t;
  t.V.resize(n * m, 3);
  t.F.resize(2 * n * m, 3);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < m; ++j) {
      const double a = 2 * M_PI * i / n, b = 2 * M_PI * j / m;
      t.V.row(i * m + j) << (R + r * std::cos(b)) * std::cos(a),
          (R + r * std::cos(b)) * std::sin(a), r * std::sin(b);
      const int p = i * m + j, q = ((i + 1) % n) * m + j, s = i * m + (j + 1) % m,
                w = ((i + 1) % n) * m + (j + 1) % m;
      t.F.row(2 * p) << p, q, w;
      t.F.row(2 * p + 1) << p, w, s;
    }
  return t;
}

TEST(TriangleBvh, NearestIsTheSmallestDistanceOverEveryTriangleWhateverTheBound) {
  const TriangleMesh mesh = torus(0.5, 0.1, 96, 24);  // 4 608 triangles
  const TriangleBvh tree(mesh);
  ASSERT_EQ(tree.triangles(), 4608);
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-0.8, 0.8), b(0.0, 0.5);
  int overlaps = 0, below = 0;
  for (int trial = 0; trial < 200; ++trial) {
    const CellHull cell = randomCell(rng, Vector3d(u(rng), u(rng), 0.3 * u(rng)));
    double scan = std::numeric_limits<double>::infinity();
    bool any_overlap = false;
    for (int f = 0; f < mesh.F.rows(); ++f) {
      const std::array<Vector3d, 3> tri = {mesh.V.row(mesh.F(f, 0)).transpose(),
                                           mesh.V.row(mesh.F(f, 1)).transpose(),
                                           mesh.V.row(mesh.F(f, 2)).transpose()};
      bool overlap = false;
      scan = std::min(scan, hullDistance({cell.data(), 8}, {tri.data(), 3}, &overlap));
      any_overlap = any_overlap || overlap;
    }
    for (const double bound : {std::numeric_limits<double>::infinity(), b(rng), 0.02}) {
      const TriangleBvh::Nearest n = tree.nearest({cell.data(), 8}, bound);
      EXPECT_EQ(n.overlap, any_overlap) << "trial " << trial;
      // Bit for bit: the same GJK on the same points, and nothing nearer skipped.
      EXPECT_EQ(n.distance, std::min(scan, bound)) << "trial " << trial << ", bound " << bound;
      below += scan < bound ? 1 : 0;
    }
    overlaps += any_overlap ? 1 : 0;
  }
  // The draws reach both sides: cells cutting the surface, and cells clear of it by less and
  // more than the bounds.
  EXPECT_GT(overlaps, 10);
  EXPECT_GT(below, 100);
  EXPECT_LT(overlaps, 190);
}

TEST(TriangleBvh, PointDistancesMatchThePolygonalSurface) {
  const TriangleBvh tree(torus(0.5, 0.1, 64, 16));
  // From the centre, the nearest surface points are the midpoints of the inner equator's
  // chords (its 64 vertices at radius R − r): (R − r) cos(π/64).
  const Vector3d centre = Vector3d::Zero();
  EXPECT_NEAR(tree.nearest({&centre, 1}, 10.0).distance, 0.4 * std::cos(M_PI / 64), 1e-12);
  // From high on the axis, the top ring's chords (radius R, height r).
  const Vector3d above(0, 0, 10.0);
  const double top = 0.5 * std::cos(M_PI / 64);
  EXPECT_NEAR(tree.nearest({&above, 1}, 100.0).distance, std::sqrt(top * top + 9.9 * 9.9), 1e-12);
  // Beyond the bound: the bound.
  EXPECT_EQ(tree.nearest({&above, 1}, 1.0).distance, 1.0);
}

// The world's mesh queries agree with each other on a dense mesh as on a box: inCollision(m)
// exactly when clearance(cap) <= m, and clearance is the smallest per-obstacle clearance.
TEST(CollisionWorld, DenseMeshQueriesAgree) {
  const Lattice lattice = unitCellLattice();
  CollisionWorld world;
  world.addMesh(torus(0.5, 0.1, 96, 24), Eigen::Isometry3d::Identity());
  world.addBox({0.05, 0.05, 0.05}, Eigen::Isometry3d(Eigen::Translation3d(0, 0, 0.5)));
  world.setBody(lattice.cells(), lattice.rest());
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-0.8, 0.8);
  int near = 0;
  for (int trial = 0; trial < 300; ++trial) {
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    pose.translation() << u(rng), u(rng), 0.4 * u(rng);
    pose.linear() =
        Eigen::AngleAxisd(3 * u(rng), Vector3d(u(rng), u(rng), 1).normalized()).toRotationMatrix();
    CollisionWorld::Placed placed = world.at(lattice.rest(), pose);
    const double c = placed.clearance(0.25);
    const std::vector<double> each = placed.clearances(0.25);
    EXPECT_EQ(c, std::min(each[0], each[1])) << "trial " << trial;
    for (const double m : {0.0, 0.01, 0.05, 0.1, 0.2}) {
      EXPECT_EQ(placed.inCollision(m), c <= m) << "trial " << trial << ", margin " << m;
      near += c <= m ? 1 : 0;
    }
  }
  EXPECT_GT(near, 200);
}

}  // namespace
}  // namespace defvol
