// Cylinder distances against an independent reference: the distance from a point to a solid
// cylinder is closed-form and convex, so its minimum over a parallelepiped (a cell, sheared) is
// found by golden-section search nested over the cell's three coordinates, to about 1e-13 m.
// Bullet's GJK was up to 14 µm too large on these cases; ours may be 1e-12 m too small, never
// larger. Then the same through the collision world: clearance, inCollision's margin, points.

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <functional>
#include <random>

#include "geometry/collision_world.h"
#include "geometry/cylinder_distance.h"
#include "tests/unit_cell_lattice.h"

namespace defvol {
namespace {

constexpr double kRadius = 0.2, kHalfHeight = 0.5;

/// The minimum over [0, 1] of a convex f, by golden-section search.
double minimize1d(const std::function<double(double)>& f) {
  const double g = (std::sqrt(5.0) - 1.0) / 2.0;
  double a = 0.0, b = 1.0, c = b - g * (b - a), d = a + g * (b - a);
  double fc = f(c), fd = f(d);
  for (int i = 0; i < 75; ++i) {
    if (fc < fd) {
      b = d, d = c, fd = fc, c = b - g * (b - a), fc = f(c);
    } else {
      a = c, c = d, fc = fd, d = a + g * (b - a), fd = f(d);
    }
  }
  return std::min({fc, fd, f(0.0), f(1.0)});
}

/// A random parallelepiped cell (origin o, edges the columns of A) near the cylinder.
struct Cell {
  Eigen::Vector3d o;
  Eigen::Matrix3d A;
  Eigen::Matrix<double, Eigen::Dynamic, 3> corners() const {
    Eigen::Matrix<double, Eigen::Dynamic, 3> P(8, 3);
    for (int i = 0; i < 8; ++i)
      P.row(i) = (o + A * Eigen::Vector3d(i & 1, (i >> 1) & 1, (i >> 2) & 1)).transpose();
    return P;
  }
  double referenceDistance() const {
    const auto at = [&](double u, double v, double w) {
      return pointCylinderDistance(o + A * Eigen::Vector3d(u, v, w), kRadius, kHalfHeight);
    };
    return minimize1d([&](double u) {
      return minimize1d(
          [&](double v) { return minimize1d([&](double w) { return at(u, v, w); }); });
    });
  }
};

Cell randomCell(std::mt19937& rng) {
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  const Eigen::Matrix3d R =
      Eigen::Quaterniond(U(rng), U(rng), U(rng), U(rng)).normalized().toRotationMatrix();
  Cell c;
  c.A = R * Eigen::Vector3d(0.1 * (1 + 0.5 * U(rng)), 0.05 * (1 + 0.5 * U(rng)),
                            0.05 * (1 + 0.5 * U(rng)))
                .asDiagonal();
  c.A.col(0) += 0.02 * Eigen::Vector3d(U(rng), U(rng), U(rng));  // sheared
  const double angle = M_PI * U(rng), radial = 0.15 + 0.2 * (U(rng) + 1.0);
  c.o << radial * std::cos(angle), radial * std::sin(angle), 0.7 * U(rng);  // sides, rims, caps
  return c;
}

TEST(CylinderDistance, MatchesTheReferenceAndIsNeverLarger) {
  std::mt19937 rng(3);
  int separated = 0, overlapping = 0;
  for (int k = 0; k < 100; ++k) {
    const Cell cell = randomCell(rng);
    const double truth = cell.referenceDistance();
    const CylinderDistance d = hullCylinderDistance(cell.corners(), kRadius, kHalfHeight);
    if (truth < 1e-9) {
      EXPECT_TRUE(d.overlap || d.distance < 1e-9) << k;
      ++overlapping;
      continue;
    }
    ++separated;
    EXPECT_FALSE(d.overlap) << k;
    EXPECT_NEAR(d.distance, truth, 1e-10) << k;
    EXPECT_LE(d.distance, truth + 1e-13) << k;  // a lower bound, up to the reference's rounding
    // The witnesses are a point of the hull and of the cylinder at that distance.
    EXPECT_NEAR((d.on_hull - d.on_cylinder).norm(), d.distance, 1e-10) << k;
    EXPECT_NEAR(pointCylinderDistance(d.on_cylinder, kRadius, kHalfHeight), 0.0, 1e-12) << k;
  }
  EXPECT_GT(separated, 60);  // the cases reach both branches
  EXPECT_GT(overlapping, 5);
}

TEST(CylinderDistance, TheCollisionWorldReportsItExactly) {
  const Lattice lattice = unitCellLattice();
  CollisionWorld world;
  Eigen::Isometry3d axis = Eigen::Isometry3d::Identity();
  axis.translation() << 0.3, -0.2, 0.1;  // the cylinder posed off the origin, tilted
  axis.linear() = Eigen::AngleAxisd(0.4, Eigen::Vector3d(1, 2, 0).normalized()).toRotationMatrix();
  world.addCylinder(kRadius, kHalfHeight, axis);
  world.setBody(lattice.cells(), lattice.rest());
  std::mt19937 rng(5);
  int checked = 0;
  for (int k = 0; k < 50; ++k) {
    // A cell at a random pose T: its corners are T's image of the rest cube.
    const Cell local = randomCell(rng);
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    Eigen::Matrix3d Q = local.A.householderQr().householderQ();
    if (Q.determinant() < 0.0)
      Q.col(0) *= -1.0;  // a rotation, not a reflection
    T.linear() = Q;
    T.translation() = local.o;
    Cell cell;
    cell.o = T * Eigen::Vector3d(0, -0.05, -0.05);
    cell.A = T.linear() * 0.1 * Eigen::Matrix3d::Identity();
    const double truth = cell.referenceDistance();
    if (truth < 0.005)
      continue;  // overlaps are Bullet's own depth; margins below want room
    ++checked;
    CollisionWorld::Placed placed = world.at(lattice.rest(), axis * T);
    EXPECT_NEAR(placed.clearance(1.0), truth, 1e-10) << k;
    EXPECT_FALSE(placed.inCollision(truth - 1e-9)) << k;
    EXPECT_TRUE(placed.inCollision(truth + 1e-9)) << k;
    const Eigen::Vector3d p = cell.o;  // a corner, as a point query
    EXPECT_NEAR(world.pointClearance(axis * p, 1.0), pointCylinderDistance(p, kRadius, kHalfHeight),
                1e-10)
        << k;
  }
  EXPECT_GT(checked, 25);
}

}  // namespace
}  // namespace defvol
