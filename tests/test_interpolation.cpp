// A motion between two states that changes the shape moves a face that nearly stays from its
// pose to its pose and lets the other follow the constraint (configuration.h, interpolate): a
// pole held by its front at a wall while its tail swings out of a window; otherwise, face A's
// pose is interpolated, as the paper does.
#include <gtest/gtest.h>

#include <cmath>

#include "core/units.h"
#include "planning/configuration.h"

namespace defvol {
namespace {

Eigen::Isometry3d pose(const Eigen::Vector3d& at, double yaw_degrees) {
  Eigen::Isometry3d p = Eigen::Isometry3d::Identity();
  p.linear() =
      Eigen::AngleAxisd(yaw_degrees * kDegree, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  p.translation() = at;
  return p;
}

Eigen::Isometry3d faceBOf(const Configuration& c) {
  return c.pose * c.constraint.faceB();
}

double apart(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b) {
  return (a.translation() - b.translation()).norm() + (a.linear() - b.linear()).norm();
}

TEST(Interpolation, AFaceHeldAtBothEndsIsHeldAllTheWay) {
  // Face B stays at the far wall while the pipe unbends (from a quarter turn to straight) and
  // its face A swings out: every state between has B exactly there.
  Configuration bent, straight;
  bent.constraint = {0.9, 0.9, 0.0, 90 * kDegree, 0.0};
  straight.constraint = {1.5, 0.0, 0.0, 0.0, 0.0};
  const Eigen::Isometry3d b = pose({1.2, 0.45, 0.4}, 0.0);
  bent.pose = b * bent.constraint.faceB().inverse();
  straight.pose = b * straight.constraint.faceB().inverse();
  ASSERT_GT((bent.pose.translation() - straight.pose.translation()).norm(), 0.5);
  for (const double t : {0.1, 0.37, 0.5, 0.9})
    EXPECT_LT(apart(faceBOf(interpolate(bent, straight, t)), b), 1e-12) << "t = " << t;
  // The same with A held (an anchored cable): A's pose is the pose throughout.
  const Eigen::Isometry3d a = pose({-1.0, 0.2, 0.3}, 30.0);
  bent.pose = straight.pose = a;
  for (const double t : {0.1, 0.5, 0.9})
    EXPECT_LT(apart(interpolate(bent, straight, t).pose, a), 1e-12) << "t = " << t;
}

TEST(Interpolation, AFaceThatNearlyStaysLeadsFromEitherEndOtherwiseFaceA) {
  // B moves 0.05, A several times that: B's frame goes straight from its pose to its pose.
  Configuration from, to;
  from.constraint = {1.2, 0.3, 0.0, 40 * kDegree, 0.0};
  to.constraint = {1.4, 0.1, 0.05, 10 * kDegree, 5 * kDegree};
  from.pose = pose({0.0, 0.0, 0.0}, 0.0);
  const Eigen::Isometry3d b_to = faceBOf(from) * pose({0.05, 0.0, 0.0}, 20.0);
  to.pose = b_to * to.constraint.faceB().inverse();
  ASSERT_GT((to.pose.translation() - from.pose.translation()).norm(), 4 * 0.05);
  const Configuration mid = interpolate(from, to, 0.5);
  const Eigen::Vector3d b_mid = faceBOf(mid).translation();
  EXPECT_LT((b_mid - 0.5 * (faceBOf(from).translation() + b_to.translation())).norm(), 1e-12);
  // Reversed, the motion passes through the same state.
  EXPECT_LT(apart(interpolate(to, from, 0.5).pose, mid.pose), 1e-12);
  // Where B moves about as far as A, A's pose is interpolated.
  Configuration near = to;
  near.pose.translation() += Eigen::Vector3d(0.0, 0.0, 0.3);
  const Configuration a_mid = interpolate(from, near, 0.5);
  EXPECT_LT((a_mid.pose.translation() - 0.5 * near.pose.translation()).norm(), 1e-12);
  // So does a rigid slide.
  Configuration slid = from;
  slid.pose.translation() += Eigen::Vector3d(0.4, -0.2, 0.1);
  EXPECT_LT((interpolate(from, slid, 0.25).pose.translation() - Eigen::Vector3d(0.1, -0.05, 0.025))
                .norm(),
            1e-12);
}

}  // namespace
}  // namespace defvol
