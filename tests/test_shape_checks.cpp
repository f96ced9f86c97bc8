// Shape validity (solve/shape_checks.h): elastic limits, inverted cells, self-intersection. Every
// shape is built analytically from the rest positions, so no solver is involved.

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numeric>
#include <random>
#include <utility>
#include <vector>

#include "body/lattice.h"
#include "solve/shape_checks.h"

namespace defvol {
namespace {

using Eigen::Vector3d;
using Pairs = std::vector<std::pair<int, int>>;

const double kPi = std::acos(-1.0);

Lattice makeLattice(const std::array<int, 3>& dims,
                    const std::array<double, 3>& spacing = {0.05, 0.05, 0.05}) {
  LatticeSettings s;
  s.dims = dims;
  s.spacing = spacing;
  s.material = Material{1.0e5, 1.0e5};
  auto lattice = Lattice::create(s);
  EXPECT_TRUE(lattice.ok()) << lattice.error().message;
  return std::move(lattice).value();
}

int cellIndex(const Lattice& lat, int i, int j, int k) {
  return (i * (lat.ny() - 1) + j) * (lat.nz() - 1) + k;
}

bool nonAdjacent(const Lattice& lat, int c1, int c2) {
  const int cy = lat.ny() - 1, cz = lat.nz() - 1;
  const std::array<int, 3> a{c1 / (cy * cz), (c1 / cz) % cy, c1 % cz};
  const std::array<int, 3> b{c2 / (cy * cz), (c2 / cz) % cy, c2 % cz};
  for (int ax = 0; ax < 3; ++ax) {
    if (std::abs(a[ax] - b[ax]) >= 2) {
      return true;
    }
  }
  return false;
}

/// Bends the rest shape about an axis parallel to z, toward +y. Points with x <= x0 stay put; the
/// next stretch of centre line, of length radius*angle, is wound around the centre (x0, radius);
/// the rest continues straight along the arc's end tangent. Cross-sections stay rigid, planar and
/// normal to the centre line, so each cell's corners are mapped exactly.
Positions bend(const Positions& rest, double x0, double radius, double angle) {
  Positions X = rest;
  for (int p = 0; p < X.rows(); ++p) {
    const double x = rest(p, 0), y = rest(p, 1);
    if (x <= x0) {
      continue;
    }
    const double arc = std::min(x - x0, radius * angle);
    const double phi = arc / radius;
    const double r = radius - y;
    X(p, 0) = x0 + r * std::sin(phi);
    X(p, 1) = radius - r * std::cos(phi);
    const double extra = x - x0 - radius * angle;
    if (extra > 0.0) {
      X(p, 0) += extra * std::cos(angle);
      X(p, 1) += extra * std::sin(angle);
    }
  }
  return X;
}

// --- limits ----------------------------------------------------------------------------------

TEST(ShapeChecksLimits, DefaultsAreValid) {
  EXPECT_TRUE(ShapeLimits{}.validate().ok());
}

TEST(ShapeChecksLimits, RejectsNonPositiveOrNonFiniteWithTheFieldName) {
  const double bad[] = {0.0, -0.1, std::numeric_limits<double>::infinity(),
                        std::numeric_limits<double>::quiet_NaN()};
  for (double v : bad) {
    ShapeLimits strain;
    strain.strain = v;
    const auto s = strain.validate();
    ASSERT_FALSE(s.ok()) << v;
    EXPECT_NE(s.error().message.find("'strain'"), std::string::npos) << s.error().message;
    EXPECT_NE(s.error().message.find("finite positive"), std::string::npos) << s.error().message;

    ShapeLimits curvature;
    curvature.curvature = v;
    const auto c = curvature.validate();
    ASSERT_FALSE(c.ok()) << v;
    EXPECT_NE(c.error().message.find("'curvature'"), std::string::npos) << c.error().message;
  }
}

// --- rest shapes -----------------------------------------------------------------------------

TEST(ShapeChecksRest, RestShapesAreCleanAndValid) {
  const std::vector<std::pair<std::array<int, 3>, std::array<double, 3>>> cases = {
      {{21, 3, 3}, {0.05, 0.05, 0.05}},
      {{4, 4, 4}, {0.05, 0.05, 0.05}},
      {{2, 2, 2}, {0.05, 0.05, 0.05}},
      {{7, 5, 2}, {0.1, 0.03, 0.02}},
  };
  for (const auto& [dims, spacing] : cases) {
    SCOPED_TRACE(::testing::Message() << dims[0] << "x" << dims[1] << "x" << dims[2]);
    const Lattice lat = makeLattice(dims, spacing);
    EXPECT_EQ(cellCount(lat), (dims[0] - 1) * (dims[1] - 1) * (dims[2] - 1));
    // i*lx − (i−1)*lx is lx only up to rounding.
    EXPECT_NEAR(maxStrain(lat, lat.rest()), 0.0, 1e-12);
    EXPECT_EQ(maxCurvature(lat, lat.rest()), 0.0);
    EXPECT_TRUE(invertedCells(lat, lat.rest()).empty());
    EXPECT_TRUE(selfIntersections(lat, lat.rest()).empty());
    const ShapeReport r = checkShape(lat, lat.rest());
    EXPECT_NEAR(r.strain_max, 0.0, 1e-12);
    EXPECT_EQ(r.curvature_max, 0.0);
    EXPECT_EQ(r.inverted_cells, 0);
    EXPECT_FALSE(r.self_intersecting);
    EXPECT_TRUE(r.valid(ShapeLimits{}));
  }
}

TEST(ShapeChecksRest, RigidMotionChangesNothing) {
  const Lattice lat = makeLattice({21, 3, 3});
  const Eigen::Matrix3d R =
      Eigen::AngleAxisd(0.7, Vector3d(1.0, -2.0, 0.5).normalized()).toRotationMatrix();
  Positions X = lat.rest();
  for (int p = 0; p < X.rows(); ++p) {
    X.row(p) = (R * lat.rest().row(p).transpose() + Vector3d(3.0, -1.0, 2.0)).transpose();
  }
  EXPECT_NEAR(maxStrain(lat, X), 0.0, 1e-12);
  EXPECT_NEAR(maxCurvature(lat, X), 0.0, 1e-12);
  EXPECT_TRUE(invertedCells(lat, X).empty());
  EXPECT_TRUE(selfIntersections(lat, X).empty());
}

// --- strain ----------------------------------------------------------------------------------

TEST(ShapeChecksStrain, UniformStretchAndCompressionAlongX) {
  for (const double scale : {1.03, 0.97}) {
    SCOPED_TRACE(scale);
    const Lattice lat = makeLattice({21, 3, 3});
    Positions X = lat.rest();
    X.col(0) *= scale;
    EXPECT_NEAR(maxStrain(lat, X), 0.03, 1e-12);
    EXPECT_EQ(maxCurvature(lat, X), 0.0);
    EXPECT_TRUE(invertedCells(lat, X).empty());
    EXPECT_TRUE(selfIntersections(lat, X).empty());
    const ShapeReport r = checkShape(lat, X);
    EXPECT_TRUE(r.withinLimits(ShapeLimits{0.031, 10.0}));
    EXPECT_FALSE(r.withinLimits(ShapeLimits{0.029, 10.0}));
  }
}

TEST(ShapeChecksStrain, OneSpringStretchedIsTheMaximum) {
  const Lattice lat = makeLattice({4, 4, 4}, {0.05, 0.04, 0.03});
  Positions X = lat.rest();
  // Pulling the corner mass along z stretches its z spring by 0.006 / 0.03 = 20 % and leaves the
  // other two springs at it longer by less.
  X(lat.index(0, 0, 0), 2) -= 0.006;
  EXPECT_NEAR(maxStrain(lat, X), 0.2, 1e-12);
}

// --- curvature -------------------------------------------------------------------------------

TEST(ShapeChecksCurvature, ShearedCellHasTheAnalyticAngle) {
  // Unequal spacings so that using the wrong pair of rest lengths would show.
  const std::array<double, 3> l{0.05, 0.04, 0.03};
  for (const auto& dims : {std::array<int, 3>{2, 2, 2}, std::array<int, 3>{21, 3, 3}}) {
    SCOPED_TRACE(dims[0]);
    const Lattice lat = makeLattice(dims, l);
    const double theta = kPi / 3.0;
    // Shifting the top layer along x by lz cot θ turns each x-z angle from 90° to θ and leaves
    // the x-y and y-z angles right.
    const double shift = l[2] / std::tan(theta);
    Positions X = lat.rest();
    for (int i = 0; i < lat.nx(); ++i) {
      for (int j = 0; j < lat.ny(); ++j) {
        X(lat.index(i, j, lat.nz() - 1), 0) += shift;
      }
    }
    const double expected = std::abs(std::cos(theta)) / (l[0] + l[2]);
    EXPECT_NEAR(maxCurvature(lat, X), expected, 1e-12);
    EXPECT_NEAR(checkShape(lat, X).curvature_max, expected, 1e-12);
    EXPECT_TRUE(invertedCells(lat, X).empty());
  }
}

TEST(ShapeChecksCurvature, CircularBendHasHalfTheCellAngle) {
  // A quarter circle of exactly 10 cells: R·π/2 = 10 lx. Along the arc the x springs are chords
  // and the y springs radii, so cos θ = sin(Δ/2) with Δ = lx/R the angle per cell.
  const Lattice lat = makeLattice({21, 3, 3});
  const double lx = 0.05;
  const double radius = 20.0 * lx / kPi;
  const Positions X = bend(lat.rest(), 5 * lx, radius, kPi / 2.0);
  EXPECT_NEAR(maxCurvature(lat, X), std::sin(lx / radius / 2.0) / (lx + 0.05), 1e-10);
}

// --- inverted cells --------------------------------------------------------------------------

TEST(ShapeChecksInverted, CornerPushedThroughTheOppositeFace) {
  const Lattice lat = makeLattice({4, 4, 4});
  const double lx = 0.05;
  Positions X = lat.rest();
  // The lattice corner belongs to cell 0 only; past the face x = lx its x edge points backwards.
  X(lat.index(0, 0, 0), 0) = 1.5 * lx;
  EXPECT_EQ(invertedCells(lat, X), std::vector<int>{0});
  EXPECT_EQ(checkShape(lat, X).inverted_cells, 1);
  EXPECT_FALSE(checkShape(lat, X).valid(ShapeLimits{1e9, 1e9}));
}

TEST(ShapeChecksInverted, InteriorMassPushedThroughItsCells) {
  const Lattice lat = makeLattice({4, 4, 4});
  const double lx = 0.05;
  Positions X = lat.rest();
  // Mass (1,1,1) moved +1.5 lx in x passes through the far faces of the four cells with i = 1 it
  // is the base corner of along x; the four cells with i = 0 are only stretched and sheared.
  X(lat.index(1, 1, 1), 0) += 1.5 * lx;
  const std::vector<int> expected = {cellIndex(lat, 1, 0, 0), cellIndex(lat, 1, 0, 1),
                                     cellIndex(lat, 1, 1, 0), cellIndex(lat, 1, 1, 1)};
  EXPECT_EQ(invertedCells(lat, X), expected);
}

TEST(ShapeChecksInverted, FoldAtANonBaseCornerIsCaught) {
  const Lattice lat = makeLattice({2, 2, 2});
  Positions X = lat.rest();
  // Push the far corner (1,1,1) inward through the plane of its three neighbours. The base
  // corner's triple does not involve it, so a check of the base corner alone would miss the fold.
  X.row(lat.index(1, 1, 1)) = Vector3d(0.01, -0.01, -0.01).transpose();
  EXPECT_EQ(invertedCells(lat, X), std::vector<int>{0});
}

TEST(ShapeChecksInverted, MirroredLatticeHasEveryCellInverted) {
  for (const auto& dims : {std::array<int, 3>{21, 3, 3}, std::array<int, 3>{4, 4, 4}}) {
    const Lattice lat = makeLattice(dims);
    Positions X = lat.rest();
    X.col(0) *= -1.0;
    std::vector<int> all(cellCount(lat));
    std::iota(all.begin(), all.end(), 0);
    EXPECT_EQ(invertedCells(lat, X), all);
    // Mirroring keeps every length and angle: only the orientation test sees it.
    EXPECT_NEAR(maxStrain(lat, X), 0.0, 1e-12);
    EXPECT_EQ(maxCurvature(lat, X), 0.0);
  }
}

TEST(ShapeChecksInverted, FlattenedCellsAreInverted) {
  const Lattice lat = makeLattice({4, 3, 2});
  Positions X = lat.rest();
  X.col(2).setZero();  // zero volume everywhere
  EXPECT_EQ(static_cast<int>(invertedCells(lat, X).size()), cellCount(lat));
}

// --- self-intersection: bent pipes -----------------------------------------------------------

TEST(ShapeChecksSelfIntersection, HairpinWithOverlappingLegsIntersects) {
  // Centre-line radius 0.03 < half the 0.1 thickness: the returning leg occupies
  // y in [0.01, 0.11], overlapping the outgoing leg's [-0.05, 0.05].
  const Lattice lat = makeLattice({21, 3, 3});
  const Positions X = bend(lat.rest(), 0.45, 0.03, kPi);
  const Pairs pairs = selfIntersections(lat, X);
  ASSERT_FALSE(pairs.empty());
  EXPECT_TRUE(std::is_sorted(pairs.begin(), pairs.end()));
  for (const auto& [c1, c2] : pairs) {
    EXPECT_LT(c1, c2);
    EXPECT_TRUE(nonAdjacent(lat, c1, c2)) << c1 << " " << c2;
  }
  // Outgoing cell i = 2 (x in [0.10, 0.15]) lies over returning cell i = 17 (x in [0.094, 0.144]).
  const std::pair<int, int> expected{cellIndex(lat, 2, 1, 0), cellIndex(lat, 17, 1, 0)};
  EXPECT_NE(std::find(pairs.begin(), pairs.end(), expected), pairs.end());
  EXPECT_TRUE(checkShape(lat, X).self_intersecting);

  const Pairs first = selfIntersections(lat, X, 1);
  ASSERT_EQ(first.size(), 1u);
  EXPECT_NE(std::find(pairs.begin(), pairs.end(), first[0]), pairs.end());
  EXPECT_EQ(selfIntersections(lat, X), pairs);  // deterministic
}

TEST(ShapeChecksSelfIntersection, UTurnWithAGapWiderThanThePipeIsClean) {
  // Legs' centre lines 2R = 0.24 apart: a gap of 0.14 > the 0.1 thickness between their faces.
  const Lattice lat = makeLattice({21, 3, 3});
  const Positions X = bend(lat.rest(), 0.3, 0.12, kPi);
  EXPECT_LT(X.col(0).minCoeff(), 0.05);  // the second leg really comes back alongside the first
  EXPECT_TRUE(selfIntersections(lat, X).empty());
  EXPECT_TRUE(invertedCells(lat, X).empty());
  EXPECT_FALSE(checkShape(lat, X).self_intersecting);
}

TEST(ShapeChecksSelfIntersection, QuarterCircleBendIsClean) {
  const Lattice lat = makeLattice({21, 3, 3});
  const Positions X = bend(lat.rest(), 0.3, 0.3, kPi / 2.0);
  EXPECT_TRUE(selfIntersections(lat, X).empty());
  EXPECT_TRUE(invertedCells(lat, X).empty());
  const ShapeReport r = checkShape(lat, X);
  EXPECT_FALSE(r.self_intersecting);
  EXPECT_EQ(r.inverted_cells, 0);
  EXPECT_GT(r.curvature_max, 0.0);
}

TEST(ShapeChecksSelfIntersection, TightHairpinOfABlockWithAGapIsClean) {
  // Inner radius 0.01: cells two apart on the inside of the bend are kept apart only by the
  // narrow inner edge of the cell between them, and the legs by a gap of 0.02. The bounding boxes
  // of many such pairs overlap, so the narrow phase decides.
  const Lattice lat = makeLattice({12, 4, 4});
  const Positions X = bend(lat.rest(), 0.1, 0.085, kPi);
  EXPECT_TRUE(invertedCells(lat, X).empty());
  EXPECT_TRUE(selfIntersections(lat, X).empty());
}

// --- self-intersection: contact at the tolerance -------------------------------------------

/// A 4×2×2 lattice folded back on itself: cell 0 at rest, cell 2 its copy turned 180° about z
/// and set beside it at +y, its near face `gap` above cell 0's top face (y = ly/2), optionally
/// offset by (dx, ·, dz) so that only an edge or a corner is shared. Cell 1 makes the U-turn;
/// it is adjacent to both and is not checked against them.
Positions foldedPair(const Lattice& lat, double gap, double dx = 0.0, double dz = 0.0) {
  const auto& l = lat.spacing();
  Positions X = lat.rest();
  for (int i = 2; i < 4; ++i) {
    for (int j = 0; j < 2; ++j) {
      for (int k = 0; k < 2; ++k) {
        const int p = lat.index(i, j, k);
        X(p, 0) = (3 - i) * l[0] + dx;
        X(p, 1) = l[1] + gap - (j - 0.5) * l[1];
        X(p, 2) = (k - 0.5) * l[2] + dz;
      }
    }
  }
  return X;
}

TEST(ShapeChecksContact, ExactlyTouchingCellsCount) {
  const Lattice lat = makeLattice({4, 2, 2});
  const Pairs expected = {{0, 2}};
  EXPECT_EQ(selfIntersections(lat, foldedPair(lat, 0.0)), expected);              // face
  EXPECT_EQ(selfIntersections(lat, foldedPair(lat, 0.0, 0.0, 0.05)), expected);   // edge
  EXPECT_EQ(selfIntersections(lat, foldedPair(lat, 0.0, 0.05, 0.05)), expected);  // corner
  EXPECT_EQ(selfIntersections(lat, foldedPair(lat, -1e-3)), expected);            // overlap
  EXPECT_EQ(selfIntersections(lat, foldedPair(lat, 1e-12)), expected);  // within 1e-9 × 0.05
  // Only the U-turn cell, flat in the plane x = lx, is inverted; cell 2 is a proper rotation.
  EXPECT_EQ(invertedCells(lat, foldedPair(lat, 0.0)), std::vector<int>{1});
}

TEST(ShapeChecksContact, SeparatedCellsDoNotCount) {
  const Lattice lat = makeLattice({4, 2, 2});
  EXPECT_TRUE(selfIntersections(lat, foldedPair(lat, 1e-3)).empty());
  EXPECT_TRUE(selfIntersections(lat, foldedPair(lat, 1e-3, 0.0, 0.05)).empty());
  EXPECT_TRUE(selfIntersections(lat, foldedPair(lat, 1e-3, 0.05, 0.05)).empty());
  EXPECT_TRUE(selfIntersections(lat, foldedPair(lat, 1e-9)).empty());  // 20 × the tolerance
  EXPECT_TRUE(selfIntersections(lat, foldedPair(lat, 0.0, 0.0, 0.05 + 1e-3)).empty());
}

// --- narrow phase on rotated and degenerate hulls --------------------------------------------

enum class CellForm { kBox, kFlat, kSegment, kPoint };

/// Cell 2's 8 corners in its own frame: a box, a square of zero thickness, a segment (a diagonal
/// pair repeated) or a single point.
std::array<Vector3d, 8> cellForm(CellForm form, const std::array<double, 3>& l) {
  std::array<Vector3d, 8> c;
  for (int n = 0; n < 8; ++n) {
    const double x = (n >> 2) * l[0], y = ((n >> 1) & 1) * l[1], z = (n & 1) * l[2];
    switch (form) {
      case CellForm::kBox:
        c[n] = Vector3d(x, y, z);
        break;
      case CellForm::kFlat:
        c[n] = Vector3d(x, 0.0, z);
        break;
      case CellForm::kSegment:
        c[n] = (n % 2 == 0) ? Vector3d::Zero() : Vector3d(l[0], l[1], l[2]);
        break;
      case CellForm::kPoint:
        c[n] = Vector3d::Zero();
        break;
    }
  }
  return c;
}

/// Cell 0 at rest; cell 2 shaped by `form`, turned by R2 and moved so that its lowest point (in y)
/// sits `gap` above the centre of cell 0's top face; then everything turned by R. The hulls'
/// distance is then exactly max(gap, 0), in a direction no bounding box is aligned with.
Positions placedPair(const Lattice& lat, CellForm form, const Eigen::Matrix3d& R2,
                     const Eigen::Matrix3d& R, double gap) {
  const auto& l = lat.spacing();
  std::array<Vector3d, 8> c = cellForm(form, l);
  int low = 0;
  for (int n = 0; n < 8; ++n) {
    c[n] = R2 * c[n];
    if (c[n].y() < c[low].y()) {
      low = n;
    }
  }
  const Vector3d target(0.5 * l[0], 0.5 * l[1] + gap, 0.0);
  const Vector3d shift = target - c[low];
  Positions X = lat.rest();
  for (int n = 0; n < 8; ++n) {
    X.row(lat.index(2 + (n >> 2), (n >> 1) & 1, n & 1)) = (c[n] + shift).transpose();
  }
  for (int p = 0; p < X.rows(); ++p) {
    X.row(p) = (R * X.row(p).transpose()).transpose();
  }
  return X;
}

Eigen::Matrix3d randomRotation(std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Eigen::Quaterniond q(u(rng), u(rng), u(rng), u(rng));
  return q.normalized().toRotationMatrix();
}

TEST(ShapeChecksNarrowPhase, RotatedHullsAtKnownDistances) {
  const Lattice lat = makeLattice({4, 2, 2});
  const double tol = 1e-9 * 0.05;
  std::mt19937 rng(12345);
  const Pairs contact = {{0, 2}};
  for (int trial = 0; trial < 200; ++trial) {
    const Eigen::Matrix3d R2 = randomRotation(rng), R = randomRotation(rng);
    for (const CellForm form : {CellForm::kBox, CellForm::kFlat, CellForm::kSegment}) {
      SCOPED_TRACE(::testing::Message() << "trial " << trial << " form " << int(form));
      for (const double gap : {-1e-3, -1e-6, 0.0, 0.2 * tol}) {
        EXPECT_EQ(selfIntersections(lat, placedPair(lat, form, R2, R, gap)), contact) << gap;
      }
      for (const double gap : {20.0 * tol, 1e-6, 1e-3}) {
        EXPECT_TRUE(selfIntersections(lat, placedPair(lat, form, R2, R, gap)).empty()) << gap;
      }
    }
  }
}

TEST(ShapeChecksNarrowPhase, PointCell) {
  const Lattice lat = makeLattice({4, 2, 2});
  std::mt19937 rng(7);
  const Eigen::Matrix3d I = Eigen::Matrix3d::Identity();
  for (int trial = 0; trial < 50; ++trial) {
    const Eigen::Matrix3d R = randomRotation(rng);
    EXPECT_EQ(selfIntersections(lat, placedPair(lat, CellForm::kPoint, I, R, 0.0)).size(), 1u);
    EXPECT_EQ(selfIntersections(lat, placedPair(lat, CellForm::kPoint, I, R, -0.01)).size(), 1u);
    EXPECT_TRUE(selfIntersections(lat, placedPair(lat, CellForm::kPoint, I, R, 1e-4)).empty());
  }
}

TEST(ShapeChecksNarrowPhase, CoincidentCellsOverlap) {
  // Every corner of cell 2 on the matching corner of cell 0 (a pipe folded flat onto itself).
  const Lattice lat = makeLattice({4, 2, 2});
  Positions X = lat.rest();
  for (int j = 0; j < 2; ++j) {
    for (int k = 0; k < 2; ++k) {
      X.row(lat.index(2, j, k)) = lat.rest().row(lat.index(1, j, k));
      X.row(lat.index(3, j, k)) = lat.rest().row(lat.index(0, j, k));
    }
  }
  EXPECT_EQ(selfIntersections(lat, X), (Pairs{{0, 2}}));
}

// --- degenerate shapes -----------------------------------------------------------------------

TEST(ShapeChecksDegenerate, CollapsedLatticeIsInvalidWithoutNaN) {
  const Lattice lat = makeLattice({4, 4, 4});
  Positions X = Positions::Zero(lat.massCount(), 3);
  EXPECT_EQ(maxStrain(lat, X), 1.0);
  EXPECT_EQ(maxCurvature(lat, X), std::numeric_limits<double>::infinity());
  EXPECT_EQ(static_cast<int>(invertedCells(lat, X).size()), cellCount(lat));
  const Pairs pairs = selfIntersections(lat, X);
  // Every non-adjacent pair coincides.
  int non_adjacent = 0;
  for (int a = 0; a < cellCount(lat); ++a) {
    for (int b = a + 1; b < cellCount(lat); ++b) {
      non_adjacent += nonAdjacent(lat, a, b);
    }
  }
  EXPECT_EQ(static_cast<int>(pairs.size()), non_adjacent);
  EXPECT_FALSE(checkShape(lat, X).valid(ShapeLimits{}));
}

TEST(ShapeChecksDegenerate, NonFinitePositionsFailEveryCheckTheyCan) {
  const Lattice lat = makeLattice({4, 4, 4});
  Positions X = lat.rest();
  X(lat.index(1, 1, 1), 1) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(maxStrain(lat, X), std::numeric_limits<double>::infinity());
  EXPECT_EQ(maxCurvature(lat, X), std::numeric_limits<double>::infinity());
  EXPECT_EQ(invertedCells(lat, X).size(), 8u);  // every cell around the mass
  EXPECT_TRUE(selfIntersections(lat, X).empty());
  EXPECT_FALSE(checkShape(lat, X).valid(ShapeLimits{}));
}

}  // namespace
}  // namespace defvol
