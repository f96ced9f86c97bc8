// θ, the yaw of B's axis, is an angle: under bounds of a whole turn the planner measures and
// interpolates it the short way round, so that B's axis at −176° and at 180° are 4° apart, not
// 356° (a U-shaped hose's fits cross ±180° as it is drawn out of its duct).
#include <gtest/gtest.h>

#include <cmath>

#include "body/material.h"
#include "core/units.h"
#include "planning/configuration.h"
#include "planning/configuration_space.h"

namespace defvol {
namespace {

Bounds boundsWithTheta(double low_degrees, double high_degrees) {
  Bounds b;
  b.constraint_min = {0.5, -1.0, -1.0, low_degrees * kDegree, -1.0};
  b.constraint_max = {1.5, 1.0, 1.0, high_degrees * kDegree, 1.0};
  b.position_min = Eigen::Vector3d::Constant(-1.0);
  b.position_max = Eigen::Vector3d::Constant(1.0);
  return b;
}

Configuration withTheta(double degrees) {
  Configuration c;
  c.constraint = {1.0, 0.2, 0.0, degrees * kDegree, 0.1};
  return c;
}

TEST(CircularTheta, AWholeTurnOfBoundsIsACircleANarrowerRangeIsNot) {
  EXPECT_TRUE(boundsWithTheta(-180, 180).circularTheta());
  EXPECT_TRUE(boundsWithTheta(0, 360).circularTheta());
  EXPECT_FALSE(boundsWithTheta(-120, 120).circularTheta());
  // On a circle every θ is inside (184° is −176°); on a range only the range.
  EXPECT_TRUE(boundsWithTheta(-180, 180).contains(withTheta(184).constraint));
  EXPECT_FALSE(boundsWithTheta(-120, 120).contains(withTheta(130).constraint));
  EXPECT_TRUE(boundsWithTheta(-120, 120).contains(withTheta(110).constraint));
}

TEST(CircularTheta, BsAxisIsTheSameAWholeTurnOn) {
  // The premise: θ and θ + 2π hold face B in one pose.
  const PipeConstraint a = withTheta(-176).constraint, b = withTheta(184).constraint;
  EXPECT_LT((a.rotation() - b.rotation()).norm(), 1e-12);
}

TEST(CircularTheta, InterpolationTurnsTheShortWayRoundOnlyOnACircle) {
  EXPECT_NEAR(thetaChange(-176 * kDegree, 180 * kDegree, true), -4 * kDegree, 1e-12);
  EXPECT_NEAR(thetaChange(-176 * kDegree, 180 * kDegree, false), 356 * kDegree, 1e-12);
  EXPECT_NEAR(thetaChange(170 * kDegree, -170 * kDegree, true), 20 * kDegree, 1e-12);
  const Configuration a = withTheta(-176), b = withTheta(180);
  EXPECT_NEAR(interpolate(a, b, 0.5, true).constraint.theta, -178 * kDegree, 1e-12);
  EXPECT_NEAR(interpolate(a, b, 0.5, false).constraint.theta, 2 * kDegree, 1e-12);
  // The end is the end's own θ exactly (a path's last state is its goal).
  EXPECT_EQ(interpolate(a, b, 1.0, true).constraint.theta, b.constraint.theta);
}

TEST(CircularTheta, TheStateSpaceMeasuresAndInterpolatesTheShortWay) {
  LatticeSettings object;
  object.dims = {11, 3, 3};
  object.spacing = {0.1, 0.02, 0.02};
  object.material = materialFromYoungPoisson(2e6, 0.3).value();
  const Lattice lattice = Lattice::create(object).value();
  for (const bool circular : {true, false}) {
    const ConfigurationSpace space(lattice, boundsWithTheta(circular ? -180 : -179, 180),
                                   std::nullopt, 1);
    const auto& s = space.space();
    ompl::base::State* a = s->allocState();
    ompl::base::State* b = s->allocState();
    ompl::base::State* mid = s->allocState();
    space.setState(withTheta(-176), a);
    space.setState(withTheta(180), b);
    // The angles' weight is L/2 (configuration_space.h).
    const double turn = (circular ? 4.0 : 356.0) * kDegree;
    EXPECT_NEAR(s->distance(a, b), 0.5 * lattice.length() * turn, 1e-9) << circular;
    s->interpolate(b, a, 0.75, mid);
    // From 180° three quarters of the 4° on: 183°, kept inside the bounds as −177°.
    const double theta = space.configuration(mid).constraint.theta;
    EXPECT_NEAR(theta, (circular ? -177.0 : -87.0) * kDegree, 1e-9) << circular;
    EXPECT_TRUE(s->satisfiesBounds(mid));
    s->freeState(a);
    s->freeState(b);
    s->freeState(mid);
  }
}

TEST(CircularTheta, ClampingIntoTheBoundsLeavesACircularThetaAsItIs) {
  const PipeConstraint c{2.0, -1.3, 0.2, 190 * kDegree, 1.2};
  const PipeConstraint on_circle = boundsWithTheta(-180, 180).clamp(c);
  EXPECT_EQ(on_circle.x, 1.5);
  EXPECT_EQ(on_circle.y, -1.0);
  EXPECT_EQ(on_circle.z, 0.2);
  EXPECT_EQ(on_circle.theta, c.theta);
  EXPECT_EQ(on_circle.phi, 1.0);
  EXPECT_NEAR(boundsWithTheta(-120, 120).clamp(c).theta, 120 * kDegree, 1e-12);
}

}  // namespace
}  // namespace defvol
