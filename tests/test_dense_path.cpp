// The dense path as handed out: joining replayed edges (a rigid move between two placements of
// one shape is a step, not a duplicate), its measures (clearance at and between states, per
// obstacle, an anchored object's base left out) and the check that stops a path breaking a
// promise from being called solved.

#include <gtest/gtest.h>

#include <random>

#include "planning/path_check.h"
#include "planning/path_measures.h"
#include "planning/path_replay.h"

namespace defvol {
namespace {

LatticeSettings smallBar() {
  LatticeSettings s;
  s.dims = {5, 2, 2};
  s.spacing = {0.1, 0.05, 0.05};
  s.material = materialFromYoungPoisson(1e6, 0.3).value();
  return s;
}

Eigen::Isometry3d at(double x, double y, double z) {
  return Eigen::Isometry3d(Eigen::Translation3d(x, y, z));
}

PathState state(const Lattice& lattice, const Eigen::Isometry3d& pose) {
  PathState s;
  s.configuration.constraint = PipeConstraint::rest(lattice);
  s.configuration.pose = pose;
  s.shape = lattice.rest();
  return s;
}

// Random paths made of edges whose states either deform (the shape changes) or only move
// rigidly (the same shape at another pose), joined as the planner joins them: every state is
// kept except the one that repeats the previous edge's end exactly.
TEST(DensePath, AppendKeepsRigidMovesAndDropsOnlyTheRepeatedWaypoint) {
  const Lattice lattice = Lattice::create(smallBar()).value();
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> step(-0.01, 0.01);
  for (int trial = 0; trial < 20; ++trial) {
    std::vector<PathState> path;
    size_t expected = 0;
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    Positions shape = lattice.rest();
    for (int edge = 0; edge < 5; ++edge) {
      std::vector<PathState> segment;
      // Each edge starts where the last ended (the waypoint), in the same shape.
      PathState first = state(lattice, pose);
      first.shape = shape;
      segment.push_back(first);
      const bool rigid = (rng() % 2) == 0;
      const int steps = 1 + static_cast<int>(rng() % 4);
      for (int k = 0; k < steps; ++k) {
        if (rigid)
          pose = at(step(rng), step(rng), step(rng)) * pose;
        else
          shape(rng() % shape.rows(), 1) += step(rng);
        PathState s = state(lattice, pose);
        s.shape = shape;
        segment.push_back(s);
      }
      expected += segment.size() - (path.empty() ? 0 : 1);
      appendSegment(path, std::move(segment));
    }
    ASSERT_EQ(path.size(), expected) << "trial " << trial;
    for (size_t k = 1; k < path.size(); ++k)
      EXPECT_GT(maxMassMotion(path[k - 1].shape, path[k - 1].configuration.pose, path[k].shape,
                              path[k].configuration.pose),
                0.0);
  }
  // Two placements of one shape 2.29 m apart, as between the cubicles: both stay.
  std::vector<PathState> path;
  appendSegment(path, {state(lattice, at(0, 0, 0)), state(lattice, at(2.29, 0, 0))});
  EXPECT_EQ(path.size(), 2u);
  // A waypoint repeated up to a quaternion's round-off is one state.
  Eigen::Isometry3d nearly = at(2.29, 0, 0);
  nearly.linear() = Eigen::Quaterniond(Eigen::Matrix3d::Identity()).normalized().toRotationMatrix();
  nearly.translation().x() += 1e-15;
  appendSegment(path, {state(lattice, nearly), state(lattice, at(2.3, 0, 0))});
  EXPECT_EQ(path.size(), 3u);
}

struct Fixture {
  Lattice lattice = Lattice::create(smallBar()).value();
  CollisionWorld world;
  PlanningProblem problem;
  PlannerSettings settings;
  Fixture() {
    problem.object = smallBar();
    problem.clearance = 0.01;
    problem.start.constraint = problem.goal.constraint = PipeConstraint::rest(lattice);
    problem.bounds.constraint_min = {0.0, -1, -1, -M_PI, -M_PI / 2};
    problem.bounds.constraint_max = {1.0, 1, 1, M_PI, M_PI / 2};
    problem.bounds.position_min = Eigen::Vector3d::Constant(-5);
    problem.bounds.position_max = Eigen::Vector3d::Constant(5);
    settings.resolution = 0.5;  // step bound 0.025 m
  }
};

// The bar (0.4 × 0.05 × 0.05, its top at z = 0.025) under a slab whose underside is at z = h:
// clearance h − 0.025 exactly.
TEST(DensePath, MeasuresClearanceAtAndBetweenStatesPerObstacle) {
  Fixture f;
  f.world.addBox({2, 2, 0.05}, at(0, 0, 0.3 + 0.05));  // underside z = 0.3
  f.world.addBox({0.05, 0.05, 0.05}, at(5, 0, 0));     // far away
  f.problem.goal.pose = at(0, 0, 0.04);
  PlanningContext ctx(f.lattice, f.problem, f.world, f.settings);
  // Up by 0.02 per step: clearances 0.275, 0.255, 0.235 (capped at 0.25).
  const std::vector<PathState> path = {state(f.lattice, at(0, 0, 0)),
                                       state(f.lattice, at(0, 0, 0.02)),
                                       state(f.lattice, at(0, 0, 0.04))};
  const PathMeasures m = measurePath(ctx, path, 0.25);
  EXPECT_NEAR(m.max_step, 0.02, 1e-12);
  EXPECT_NEAR(m.min_clearance, 0.235, 1e-6);
  // (0.25 + 0.235 − 0.02) / 2: every mass on a straight line, distance 1-Lipschitz.
  EXPECT_NEAR(m.min_clearance_between, 0.2325, 1e-6);
  ASSERT_EQ(m.clearance_by_obstacle.size(), 2u);
  EXPECT_NEAR(m.clearance_by_obstacle[0], 0.235, 1e-6);
  EXPECT_NEAR(m.clearance_by_obstacle[1], 0.25, 1e-9);  // the cap
  EXPECT_EQ(pathProblem(ctx, path, m), "");
}

// The measures skip states whose clearance bound cannot decide a minimum. On random walks that
// graze, touch and leave the obstacles (and pass beyond the cap), they must equal measuring
// every state, bit for bit.
TEST(DensePath, MeasuresEqualThoseOfMeasuringEveryState) {
  Fixture f;
  f.world.addBox({2, 2, 0.05}, at(0, 0, 0.35));        // a ceiling, underside z = 0.3
  f.world.addBox({0.05, 0.3, 0.3}, at(0.7, 0, 0.1));   // a post beyond the bar's end
  f.world.addCylinder(0.05, 0.4, at(-0.3, 0.2, 0.0));  // and one beside it
  f.problem.anchor_base = {false, true, false};        // the post as if it were a base
  PlanningContext ctx(f.lattice, f.problem, f.world, f.settings);
  const double cap = 0.25, bound = ctx.stepBound();
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> move(-1.0, 1.0);
  for (int trial = 0; trial < 10; ++trial) {
    std::vector<PathState> path = {state(f.lattice, at(0, 0, 0))};
    Eigen::Vector3d p = Eigen::Vector3d::Zero();
    for (int k = 0; k < 300; ++k) {
      // One draw at a time (arguments' order is the compiler's), z first as GCC drew them.
      const double dz = move(rng), dy = move(rng), dx = move(rng);
      const Eigen::Vector3d d(dx, dy, dz);
      p += 0.9 * bound * d.normalized();
      p.z() = std::clamp(p.z(), -0.4, 0.3);
      path.push_back(state(f.lattice, at(p.x(), p.y(), p.z())));
    }
    PathMeasures every;
    every.min_clearance = every.min_clearance_between = cap;
    every.clearance_by_obstacle.assign(3, cap);
    double previous = cap;
    for (size_t k = 0; k < path.size(); ++k) {
      const std::vector<double> c =
          ctx.world().at(path[k].shape, path[k].configuration.pose).clearances(cap);
      double here = cap;
      for (size_t o = 0; o < c.size(); ++o) {
        every.clearance_by_obstacle[o] = std::min(every.clearance_by_obstacle[o], c[o]);
        if (!f.problem.anchor_base[o])
          here = std::min(here, c[o]);
      }
      every.min_clearance = std::min(every.min_clearance, here);
      if (k > 0) {
        const double step = maxMassMotion(path[k - 1].shape, path[k - 1].configuration.pose,
                                          path[k].shape, path[k].configuration.pose);
        every.min_clearance_between =
            std::min(every.min_clearance_between, 0.5 * (previous + here - step));
      }
      previous = here;
    }
    const PathMeasures m = measurePath(ctx, path, cap);
    EXPECT_EQ(m.min_clearance, every.min_clearance) << "trial " << trial;
    EXPECT_EQ(m.min_clearance_between, every.min_clearance_between) << "trial " << trial;
    EXPECT_EQ(m.clearance_by_obstacle, every.clearance_by_obstacle) << "trial " << trial;
    EXPECT_LT(m.min_clearance, cap) << "the walk should come within the cap";
  }
}

TEST(DensePath, TheAnchoredFacesBaseIsNotThePathsClearance) {
  Fixture f;
  // The base 0.02 behind face A (x ≤ −0.02); a post 0.1 beyond the far end (x ≥ 0.5).
  f.world.addBox({0.1, 0.2, 0.2}, at(-0.12, 0, 0));
  f.world.addBox({0.05, 0.2, 0.2}, at(0.55, 0, 0));
  f.problem.anchor = Eigen::Isometry3d::Identity();
  const std::vector<bool> base = anchorBase(f.problem, f.lattice, f.world);
  ASSERT_EQ(base.size(), 2u);
  EXPECT_TRUE(base[0]);
  EXPECT_FALSE(base[1]);
  f.problem.anchor_base = base;
  PlanningContext ctx(f.lattice, f.problem, f.world, f.settings);
  const std::vector<PathState> path = {state(f.lattice, Eigen::Isometry3d::Identity()),
                                       state(f.lattice, Eigen::Isometry3d::Identity())};
  const PathMeasures m = measurePath(ctx, path, 0.25);
  EXPECT_NEAR(m.clearance_by_obstacle[0], 0.02, 1e-6);
  EXPECT_NEAR(m.min_clearance, 0.1, 1e-6);
  // A free object has no base.
  f.problem.anchor.reset();
  EXPECT_EQ(anchorBase(f.problem, f.lattice, f.world), std::vector<bool>(2, false));
}

TEST(DensePath, APathBreakingAPromiseIsCaught) {
  Fixture f;
  f.world.addBox({0.5, 0.5, 0.05}, at(0, 0, -0.3));
  PlanningContext ctx(f.lattice, f.problem, f.world, f.settings);
  // Start and goal at the same place, a jump of 2.29 m in between.
  std::vector<PathState> path = {state(f.lattice, at(0, 0, 0)), state(f.lattice, at(2.29, 0, 0)),
                                 state(f.lattice, at(0, 0, 0))};
  EXPECT_NE(pathProblem(ctx, path, measurePath(ctx, path, 0.25)).find("step bound"),
            std::string::npos);
  // Within the step bound but into the slab.
  path = {state(f.lattice, at(0, 0, 0))};
  for (int k = 1; k <= 12; ++k)
    path.push_back(state(f.lattice, at(0, 0, -0.02 * k)));
  for (int k = 11; k >= 0; --k)
    path.push_back(state(f.lattice, at(0, 0, -0.02 * k)));
  const std::string why = pathProblem(ctx, path, measurePath(ctx, path, 0.25));
  EXPECT_NE(why.find("obstacle"), std::string::npos) << why;
  // Ending elsewhere than the goal.
  path = {state(f.lattice, at(0, 0, 0)), state(f.lattice, at(0.01, 0, 0))};
  EXPECT_NE(pathProblem(ctx, path, measurePath(ctx, path, 0.25)).find("goal"), std::string::npos);
}

}  // namespace
}  // namespace defvol
