// Threading routes (planning/passages/taut_way.h, threading_route.h): a way pulled taut keeps
// to its side of a thin post and contracts where nothing holds it, keeps its clearance, and on
// the woven cable's scene goes where the goal's shape goes — through the rack's first window and
// back through the second — where the shortest way from B's start to its goal stays in front.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include "core/units.h"
#include "geometry/collision_world.h"
#include "load_scenario_or_abort.h"
#include "planning/passages/taut_way.h"
#include "planning/passages/threading_route.h"
#include "planning/planning_context.h"
#include "scenario/scenario_world.h"

namespace defvol {
namespace {

using Eigen::Vector3d;

/// The distance to a vertical post of radius r through the origin.
ClearanceField post(double r) {
  return [r](const Vector3d& p) { return std::hypot(p.x(), p.y()) - r; };
}

double lengthOf(const Eigen::MatrixX3d& p) {
  double l = 0.0;
  for (Eigen::Index i = 1; i < p.rows(); ++i)
    l += (p.row(i) - p.row(i - 1)).norm();
  return l;
}

/// A square detour from (-1, -0.5) round the far side (y = 0.5) of the post to (1, -0.5).
Eigen::MatrixX3d detour() {
  Eigen::MatrixX3d p(4, 3);
  p << -1, -0.5, 0, -1, 0.5, 0, 1, 0.5, 0, 1, -0.5, 0;
  return p;
}

TautSettings settings(double keep, double want) {
  TautSettings s;
  s.keep = keep;
  s.want = want;
  s.spacing = 0.05;
  return s;
}

TEST(TautWay, TrianglesAreFreeOnlyWhereTheyMissThePost) {
  const ClearanceField f = post(0.02);
  EXPECT_TRUE(triangleFree(f, {0.5, 0, 0}, {1, 0, 0}, {0.7, 0.4, 0}, 0.01));
  // Round the post, its corners each 0.3 away: every ball about a corner is free.
  EXPECT_FALSE(triangleFree(f, {-0.3, -0.3, 0}, {0.3, -0.3, 0}, {0, 0.3, 0}, 0.01));
  // A triangle whose edge passes 0.05 from the post: free of it, not clear by 0.06.
  EXPECT_TRUE(triangleFree(f, {-1, 0.07, 0}, {1, 0.07, 0}, {0, 0.5, 0}, 0.0));
  EXPECT_FALSE(triangleFree(f, {-1, 0.07, 0}, {1, 0.07, 0}, {0, 0.5, 0}, 0.06));
}

// Where nothing holds it, the detour contracts to the straight line between its ends.
TEST(TautWay, ContractsWhereNothingHoldsIt) {
  const ClearanceField far = [](const Vector3d&) { return 10.0; };
  const Eigen::MatrixX3d w = pullTaut(detour(), far, settings(0.02, 0.05));
  EXPECT_NEAR(lengthOf(w), 2.0, 1e-9);
  for (Eigen::Index i = 0; i < w.rows(); ++i)
    EXPECT_NEAR(w(i, 1), -0.5, 1e-9);
}

// Round a post 0.04 thick it stays on the far side: the closed-form taut string from (-1, -0.5)
// to (1, -0.5) round a disc of radius ρ = r + keep, two tangents and the arc between, is its
// shortest possible length; pushed out to `want` it is longer, never shorter.
TEST(TautWay, KeepsToItsSideOfAThinPostAndItsClearance) {
  const double r = 0.02, keep = 0.02, want = 0.1;
  const ClearanceField f = post(r);
  const Eigen::MatrixX3d w = pullTaut(detour(), f, settings(keep, want));
  const double rho = r + keep;
  const double d = std::hypot(1.0, 0.5);  // each end's distance from the post
  const double tangent = std::sqrt(d * d - rho * rho);
  const double arc = kPi + 2.0 * std::atan2(0.5, 1.0) - 2.0 * std::acos(rho / d);
  const double shortest = 2.0 * tangent + rho * arc;
  bool far_side = false;
  for (Eigen::Index i = 0; i < w.rows(); ++i) {
    EXPECT_GE(f(w.row(i).transpose()), keep - 1e-12);
    if (std::abs(w(i, 0)) < 0.05)
      far_side = far_side || w(i, 1) > 0.0;
  }
  EXPECT_TRUE(far_side);
  EXPECT_GE(lengthOf(w), shortest - 1e-9);
  EXPECT_LT(lengthOf(w), 0.7 * lengthOf(detour()));
  // Where it passes the post it was pushed out towards `want`.
  double nearest = 1e9;
  for (Eigen::Index i = 0; i < w.rows(); ++i)
    nearest = std::min(nearest, f(w.row(i).transpose()));
  EXPECT_GT(nearest, 0.5 * want);
}

TEST(ThreadingRoute, GoesThroughTheRacksFirstWindowAndBackThroughTheSecond) {
  const Scenario sc = loadOrAbort(std::string(SCENARIO_DIR) + "/bending/cable_weave.yaml");
  const Lattice lattice = Lattice::create(sc.problem.object).value();
  CollisionWorld world;
  addObstacles(sc, world);
  PlanningContext ctx(lattice, sc.problem, world, sc.planner);
  const std::optional<ThreadingRoute> route = threadingRoute(ctx);
  ASSERT_TRUE(route.has_value());
  const std::vector<Vector3d>& p = route->way.points();
  // Where it crosses the rack's plane y = 0, and which way.
  std::vector<double> crossings;
  for (std::size_t i = 0; i + 1 < p.size(); ++i)
    if (p[i].y() * p[i + 1].y() < 0.0) {
      const double f = p[i].y() / (p[i].y() - p[i + 1].y());
      crossings.push_back(p[i].x() + f * (p[i + 1].x() - p[i].x()));
    }
  ASSERT_EQ(crossings.size(), 2u);
  // Windows between the posts' faces (x = -0.31 … -0.02 and 0.02 … 0.35), less the face's
  // half-diagonal and the margin.
  EXPECT_GT(crossings[0], -0.31 + 0.02);
  EXPECT_LT(crossings[0], -0.02 - 0.02);
  EXPECT_GT(crossings[1], 0.02 + 0.02);
  EXPECT_LT(crossings[1], 0.35 - 0.02);
  EXPECT_NEAR((p.front() - (*sc.problem.anchor * sc.problem.start.constraint.centre())).norm(), 0,
              1e-9);
  EXPECT_NEAR((p.back() - (*sc.problem.anchor * sc.problem.goal.constraint.centre())).norm(), 0,
              1e-9);
  for (std::size_t i = 0; i < p.size(); ++i)
    EXPECT_GT(route->way.room(route->way.arcAt(i)), 0.015) << i;
}

}  // namespace
}  // namespace defvol
