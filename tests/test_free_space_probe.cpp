// The free-space probes the passages draw their arcs from, against geometry whose answers are
// known: rays to a box's face, a slot's width and height, chords and sagittas of arcs, and the
// plane of a circle through a window between two shallow rooms.
#include <gtest/gtest.h>

#include <cmath>

#include "core/units.h"
#include "planning/passages/free_space_probe.h"

namespace defvol {
namespace {

using Eigen::Vector3d;

Eigen::Isometry3d at(double x, double y, double z) {
  return Eigen::Isometry3d(Eigen::Translation3d(x, y, z));
}

TEST(FreeSpaceProbe, ARayReachesTheFirstFaceItMeets) {
  CollisionWorld world;
  world.addBox({0.5, 0.5, 0.5}, at(2, 0, 0));  // x in [1.5, 2.5]
  // Sphere tracing stops within its touching distance (1e-4 of the cap) of the face.
  EXPECT_NEAR(reachFrom(world, Vector3d::Zero(), Vector3d::UnitX(), 3.0), 1.5, 3e-4);
  // Nothing that way: the cap.
  EXPECT_EQ(reachFrom(world, Vector3d::Zero(), -Vector3d::UnitX(), 3.0), 3.0);
}

// A slot 0.3 long (y) and 0.07 high (z) through a wall normal to x: its long axis is y, its
// width 0.3 and height 0.07, centred where it is, whichever point of it the probe starts from.
TEST(FreeSpaceProbe, MeasuresASlotsWidthHeightAndCentre) {
  CollisionWorld world;
  world.addBox({0.05, 1.0, 0.5}, at(0, -1.15, 0));    // y < -0.15
  world.addBox({0.05, 1.0, 0.5}, at(0, 1.15, 0));     // y > 0.15
  world.addBox({0.05, 0.15, 0.5}, at(0, 0, 0.535));   // z > 0.035
  world.addBox({0.05, 0.15, 0.5}, at(0, 0, -0.535));  // z < -0.035
  const Opening o = measureOpening(world, {0, 0.05, 0.01}, Vector3d::UnitX(), 1.5);
  EXPECT_NEAR(std::abs(o.long_axis.y()), 1.0, 1e-6);
  EXPECT_NEAR(o.width, 0.3, 1e-3);
  EXPECT_NEAR(o.height, 0.07, 1e-3);
  EXPECT_LT((o.centre - Vector3d::Zero()).norm(), 1e-3);
}

TEST(FreeSpaceProbe, FittingCurvaturesAreThoseWhoseChordAndSagittaFit) {
  const double L = 1.5;
  // A straight pipe fits a slot longer than itself; bent, until its sagitta is the height.
  const auto loose = fittingCurvatures(L, 2.0, 0.1, 10.0);
  ASSERT_TRUE(loose);
  EXPECT_EQ(loose->first, 0.0);
  const double k = loose->second;  // (1 − cos(κL/2)) / κ = 0.1
  EXPECT_NEAR((1.0 - std::cos(0.5 * k * L)) / k, 0.1, 1e-9);
  // A slot shorter than the pipe needs a bend whose chord 2 sin(κL/2)/κ is its width.
  const auto tight = fittingCurvatures(L, 1.2, 0.5, 10.0);
  ASSERT_TRUE(tight);
  EXPECT_NEAR(2.0 * std::sin(0.5 * tight->first * L) / tight->first, 1.2, 1e-9);
  // Too short and too low at once: none.
  EXPECT_FALSE(fittingCurvatures(L, 1.2, 0.05, 10.0));
}

// Two rooms 0.6 deep (y), 2.4 long (x) and 0.8 high (z) either side of a partition with a
// window at the origin: a circle through the window along y has most room lying flat (normal
// ±z); standing up, it leaves through floor or roof within half a metre.
TEST(FreeSpaceProbe, TheRoomiestPlaneOfACircleThroughAWindowLiesAlongTheRooms) {
  CollisionWorld world;
  const double t = 0.05;
  for (const double side : {-1.0, 1.0}) {
    world.addBox({1.2, 0.5 * t, 0.4}, at(0, side * (0.75 + 0.5 * t), 0));  // outer walls
    world.addBox({0.5 * t, 0.75, 0.4}, at(side * (1.2 + 0.5 * t), 0, 0));  // end walls
    world.addBox({1.2, 0.75, 0.5 * t}, at(0, 0, side * (0.4 + 0.5 * t)));  // floor, roof
    // The partition (y in [-0.15, 0.15]) but for the window x, z in [-0.15, 0.15].
    world.addBox({0.525, 0.15, 0.4}, at(side * 0.675, 0, 0));
    world.addBox({0.15, 0.15, 0.125}, at(0, 0, side * 0.275));
  }
  ArcTrack arc;
  arc.p = Vector3d::Zero();
  arc.t = Vector3d::UnitY();
  arc.kappa = 1.8;  // R = 0.56: fits the rooms' depth lying flat, not their height standing
  const Vector3d n = roomiestNormal(world, arc, 1.5, 0.025);
  EXPECT_GT(std::abs(n.z()), std::cos(15.0 * kDegree)) << n.transpose();
}

}  // namespace
}  // namespace defvol
