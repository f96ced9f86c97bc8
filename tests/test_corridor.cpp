// The workspace corridor: its curve geometry, laying a pipe along it, the L-hole's tunnel, and
// properties of the search on random worlds (open space, walls with holes, sealed boxes): it
// finds a corridor whenever the free cells join the ends, every point of it keeps its clearance,
// and when there is none it says why.

#include <gtest/gtest.h>

#include <random>

#include "planning/corridor/corridor_guide.h"
#include "planning/corridor/grid_search.h"
#include "planning/corridor/opening_axis.h"
#include "planning/corridor/pipe_laying.h"
#include "scenario/scenario_loader.h"
#include "scenario/scenario_world.h"
#include "tests/load_scenario_or_abort.h"

namespace defvol {
namespace {

Scenario load(const std::string& path) {
  return loadOrAbort(path);
}

TEST(Corridor, ArcLengthTangentAndProjection) {
  const Corridor c({{0, 0, 0}, {1, 0, 0}, {1, 2, 0}});  // an L: 1 along x, then 2 along y
  EXPECT_DOUBLE_EQ(c.length(), 3.0);
  EXPECT_TRUE(c.at(0.5).isApprox(Eigen::Vector3d(0.5, 0, 0)));
  EXPECT_TRUE(c.at(2.0).isApprox(Eigen::Vector3d(1, 1, 0)));
  EXPECT_TRUE(c.at(-1.0).isApprox(Eigen::Vector3d(-1, 0, 0)));  // extended straight
  EXPECT_TRUE(c.at(4.0).isApprox(Eigen::Vector3d(1, 3, 0)));
  EXPECT_TRUE(c.tangent(2.0, 0.5).isApprox(Eigen::Vector3d::UnitY()));
  EXPECT_TRUE(c.tangent(1.0, 0.5).isApprox(Eigen::Vector3d(1, 1, 0).normalized()));  // the corner
  EXPECT_NEAR(c.project({0.3, -0.2, 0.1}), 0.3, 1e-12);
  EXPECT_NEAR(c.project({1.5, 1.5, 0}), 2.5, 1e-12);
}

TEST(Corridor, LayingAPipeGivesItsConstraintAndPose) {
  const double L = 0.6;
  // Straight: the rest constraint, face A half a length behind the centre.
  const Corridor straight({{0, 0, 0}, {0, 0, -2}});
  const Configuration rest = configurationOf(layAlong(straight, 1.0, L, true), 0.3);
  EXPECT_NEAR(rest.constraint.x, L, 1e-12);
  EXPECT_NEAR(std::hypot(rest.constraint.y, rest.constraint.z), 0.0, 1e-12);
  EXPECT_NEAR(std::hypot(rest.constraint.theta, rest.constraint.phi), 0.0, 1e-12);
  EXPECT_TRUE(rest.pose.translation().isApprox(Eigen::Vector3d(0, 0, -0.7)));
  EXPECT_TRUE((rest.pose.linear() * Eigen::Vector3d::UnitX()).isApprox(-Eigen::Vector3d::UnitZ()));
  // Round a corner, either way: the constraint puts face B where it was laid, along the curve.
  const Corridor bend({{0, 0, 1}, {0, 0, 0}, {1, 0, 0}});
  for (const bool forward : {true, false}) {
    const PipeEnds ends = layAlong(bend, 1.0, L, forward);
    const Configuration cfg = configurationOf(ends, -1.1);
    EXPECT_TRUE((cfg.pose * cfg.constraint.centre()).isApprox(ends.b, 1e-12));
    EXPECT_TRUE((cfg.pose.linear() * cfg.constraint.axis()).isApprox(ends.axis_b, 1e-12));
    EXPECT_TRUE(cfg.pose.linear().isUnitary(1e-12));
    EXPECT_NEAR(cfg.pose.linear().determinant(), 1.0, 1e-12);
  }
}

TEST(OpeningAxis, FindsTheLongAxisOfASlotAndTheRollOntoIt) {
  // A slot along x through a wall in the x-z plane, 0.3 wide (x) and 0.07 high (z), its axis
  // tilted: the wall's four bars turned by 30 degrees about y.
  CollisionWorld world;
  Eigen::Isometry3d turn = Eigen::Isometry3d::Identity();
  turn.linear() = Eigen::AngleAxisd(0.5236, Eigen::Vector3d::UnitY()).toRotationMatrix();
  for (const auto& [centre, half] :
       {std::pair<Eigen::Vector3d, Eigen::Vector3d>{{0, 0, 0.535}, {1, 0.05, 0.5}},
        {{0, 0, -0.535}, {1, 0.05, 0.5}},
        {{0.65, 0, 0}, {0.5, 0.05, 0.1}},
        {{-0.65, 0, 0}, {0.5, 0.05, 0.1}}}) {
    Eigen::Isometry3d pose = turn;
    pose.translation() = turn.linear() * centre;
    world.addBox(half, pose);
  }
  const Eigen::Vector3d axis = openingLongAxis(world, Eigen::Vector3d::Zero(), {0, 1, 0}, 0.1);
  const Eigen::Vector3d expected = turn.linear() * Eigen::Vector3d::UnitX();
  EXPECT_GT(std::abs(axis.dot(expected)), std::cos(5.0 * M_PI / 180.0));  // within a step
  EXPECT_NEAR(axis.dot(Eigen::Vector3d::UnitY()), 0.0, 1e-12);
  // The roll about y that turns z onto the slot's axis turns it within a step of it.
  const double roll = rollOnto(Eigen::Vector3d::UnitY(), Eigen::Vector3d::UnitZ(), axis);
  const Eigen::Vector3d rolled =
      Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitY()) * Eigen::Vector3d::UnitZ();
  EXPECT_TRUE(rolled.isApprox(axis, 1e-12));
  EXPECT_EQ(rollOnto(Eigen::Vector3d::UnitY(), Eigen::Vector3d::UnitZ(), {0, 1, 0}), 0.0);
}

TEST(Corridor, ThreadsTheLHole) {
  const Scenario sc = load(std::string(SCENARIO_DIR) + "/l_hole.yaml");
  CollisionWorld world;
  addObstacles(sc, world);
  CorridorSettings settings;
  settings.min_clearance = 0.5 * std::hypot(0.04, 0.04) + sc.problem.clearance;
  settings.cell = settings.min_clearance;
  const Eigen::Vector3d from(0, 0, 0.8), to(0.85, 0, 0);  // start's and goal's centroids
  const Eigen::AlignedBox3d box(Eigen::Vector3d(-1.2, -1.2, -0.9), Eigen::Vector3d(1.2, 1.2, 1.8));
  const CorridorSearch search = findCorridor(world, from, to, box, settings);
  ASSERT_EQ(search.outcome, CorridorOutcome::kFound);
  const std::optional<Corridor>& c = search.corridor;
  ASSERT_TRUE(c);
  EXPECT_TRUE(c->points().front().isApprox(from));
  EXPECT_TRUE(c->points().back().isApprox(to));
  // Down the vertical leg and out of the horizontal one: no shorter way round the plate exists
  // within the box, and the tunnel's whole length is about 0.8 + 0.85 m less the corner.
  EXPECT_GT(c->length(), 1.4);
  EXPECT_LT(c->length(), 1.8);
  for (double s = 0.0; s <= c->length(); s += 0.01) {
    const Eigen::Vector3d p = c->at(s);
    EXPECT_GE(world.pointClearance(p, 0.25), settings.min_clearance - 1e-9) << p.transpose();
    if (p.z() < 0.4 && p.x() < 0.4) {  // inside the cube: within the tunnel's section
      EXPECT_LT(std::max(std::abs(p.y()), std::min(std::abs(p.x()), std::abs(p.z()))), 0.11);
    }
  }
  // The goal inside the cube's solid: no corridor, for want of room at that end.
  const CorridorSearch sealed =
      findCorridor(world, from, Eigen::Vector3d(-0.3, 0.3, -0.3), box, settings);
  EXPECT_FALSE(sealed.corridor);
  EXPECT_EQ(sealed.outcome, CorridorOutcome::kBlockedEnd) << toString(sealed.outcome);
}

// More routes only through other openings. The L-hole's tunnel (0.22 wide) is the only way
// down, and the next-best route the search finds is the same tunnel along its wall, 0.09 m from
// the first: counted as a route (the defect: routes near the avoid radius apart in one passage
// were "new"), it took a third of the laid samples each and wasted them. A wall with two holes
// has two ways through, and both are found.
TEST(CorridorSearch, FindsAnotherRouteOnlyThroughAnotherOpening) {
  const Scenario sc = load(std::string(SCENARIO_DIR) + "/l_hole.yaml");
  CollisionWorld l_hole;
  addObstacles(sc, l_hole);
  const CorridorSettings tunnel =
      CorridorSettings::forClearance(0.5 * std::hypot(0.04, 0.04) + 0.005);
  const Eigen::AlignedBox3d l_box(Eigen::Vector3d(-1.2, -1.2, -0.9),
                                  Eigen::Vector3d(1.2, 1.2, 1.8));
  const CorridorSet one = findCorridors(l_hole, Eigen::Vector3d(0, 0, 0.8),
                                        Eigen::Vector3d(0.85, 0, 0), l_box, tunnel, 3);
  ASSERT_EQ(one.outcome, CorridorOutcome::kFound);
  EXPECT_EQ(one.corridors.size(), 1u);
  // Each cell is measured once however often the searches reach it: at most the neighbours of
  // the cells they expanded (26 each), and no more than the grid holds.
  EXPECT_GT(one.measured, 0);
  EXPECT_LE(one.measured, 26 * one.expanded);
  const double cell = tunnel.cell;
  EXPECT_LE(static_cast<double>(one.measured), (l_box.sizes() / cell).array().ceil().prod() * 2.0);

  // A wall at x = 0 with two 0.24 m square holes, at y = -0.35 and y = +0.35.
  CollisionWorld wall;
  const double big = 3.0, half_hole = 0.12;
  const auto add = [&](double y0, double y1, double z0, double z1) {
    wall.addBox({0.05, 0.5 * (y1 - y0), 0.5 * (z1 - z0)},
                Eigen::Isometry3d(Eigen::Translation3d(0, 0.5 * (y0 + y1), 0.5 * (z0 + z1))));
  };
  add(-big, -0.35 - half_hole, -big, big);
  add(-0.35 + half_hole, 0.35 - half_hole, -big, big);
  add(0.35 + half_hole, big, -big, big);
  for (const double y : {-0.35, 0.35}) {
    add(y - half_hole, y + half_hole, -big, -half_hole);
    add(y - half_hole, y + half_hole, half_hole, big);
  }
  const CorridorSettings settings = CorridorSettings::forClearance(0.05);
  const Eigen::AlignedBox3d box(Eigen::Vector3d(-1, -1, -1), Eigen::Vector3d(1, 1, 1));
  const CorridorSet two = findCorridors(wall, Eigen::Vector3d(-0.6, 0, 0),
                                        Eigen::Vector3d(0.6, 0, 0), box, settings, 3);
  ASSERT_EQ(two.corridors.size(), 2u);
  // Where each crosses the wall's plane: through different holes.
  std::vector<double> crossings;
  for (const Corridor& c : two.corridors)
    for (double s = 0.0; s < c.length(); s += 0.005)
      if (c.at(s).x() <= 0.0 && c.at(s + 0.005).x() > 0.0)
        crossings.push_back(c.at(s).y());
  ASSERT_EQ(crossings.size(), 2u);
  EXPECT_NEAR(std::abs(crossings[0]), 0.35, half_hole);
  EXPECT_NEAR(crossings[0], -crossings[1], 2.0 * half_hole);
}

/// Every point of the corridor, sampled every `ds`, keeps the clearance it promises.
void expectClearance(CollisionWorld& world, const Corridor& c, const CorridorSettings& settings) {
  // The ends are the given points, which need not keep it: within a cell of them, half of it.
  const double ds = 0.1 * settings.cell;
  for (double s = 0.0; s <= c.length(); s += ds) {
    const Eigen::Vector3d p = c.at(s);
    const bool near_end = s < settings.cell || s > c.length() - settings.cell;
    const double needed = near_end ? 0.5 * settings.min_clearance : settings.min_clearance;
    ASSERT_GE(world.pointClearance(p, 1.0), needed - 1e-9)
        << "at s = " << s << ": " << p.transpose();
  }
}

Eigen::Vector3d uniformIn(std::mt19937& rng, const Eigen::AlignedBox3d& box) {
  Eigen::Vector3d p;
  for (int a = 0; a < 3; ++a)
    p[a] = std::uniform_real_distribution<double>(box.min()[a], box.max()[a])(rng);
  return p;
}

// Open space in front of a wall: every pair of points with room around them is joined (the
// defect this guards against: float path costs compared with double ones to 1e-9 dropped good
// queue entries, and 23 of 30 such pairs had no corridor).
TEST(CorridorSearch, JoinsEveryPairInOpenSpaceBeforeAWall) {
  CollisionWorld world;
  world.addBox({0.05, 1.0, 1.0}, Eigen::Isometry3d(Eigen::Translation3d(1.0, 0, 0)));
  CorridorSettings settings;
  settings.min_clearance = 0.06;
  settings.cell = 0.06;
  const Eigen::AlignedBox3d box(Eigen::Vector3d(-1, -1, -1), Eigen::Vector3d(0.9, 1, 1));
  const Eigen::AlignedBox3d ends(Eigen::Vector3d(-0.8, -0.8, -0.8), Eigen::Vector3d(0.8, 0.8, 0.8));
  std::mt19937 rng(11);
  for (int trial = 0; trial < 30; ++trial) {
    SCOPED_TRACE("trial " + std::to_string(trial));
    const Eigen::Vector3d from = uniformIn(rng, ends), to = uniformIn(rng, ends);
    const CorridorSearch search = findCorridor(world, from, to, box, settings);
    ASSERT_EQ(search.outcome, CorridorOutcome::kFound) << toString(search.outcome);
    ASSERT_TRUE(search.corridor);
    const Corridor& c = *search.corridor;
    EXPECT_TRUE(c.points().front().isApprox(from));
    EXPECT_TRUE(c.points().back().isApprox(to));
    // In the open, near the straight line: the clearance term bends it only near the walls
    // and the box's faces, and the grid's staircase is relaxed.
    EXPECT_LT(c.length(), 1.3 * (to - from).norm() + 2.0 * settings.cell);
    expectClearance(world, c, settings);
  }
}

// A wall across the whole box with one square hole at a random place: start on one side, goal
// on the other; the corridor goes through the hole, keeps its clearance, and with the hole
// closed there is none, for want of a passage (not of time or cells).
TEST(CorridorSearch, FindsTheHoleInARandomWallOrSaysThereIsNone) {
  std::mt19937 rng(5);
  const double half_hole = 0.12;  // the hole is 0.24 square
  CorridorSettings settings;
  settings.min_clearance = 0.05;
  settings.cell = 0.04;
  const Eigen::AlignedBox3d box(Eigen::Vector3d(-1, -1, -1), Eigen::Vector3d(1, 1, 1));
  for (int trial = 0; trial < 8; ++trial) {
    SCOPED_TRACE("trial " + std::to_string(trial));
    std::uniform_real_distribution<double> centre(-0.6, 0.6);
    const double hy = centre(rng), hz = centre(rng);
    // The wall x in [-0.05, 0.05] as four boxes round the hole, reaching past the search box.
    const auto wall = [&](CollisionWorld& w, bool open) {
      const double big = 3.0;
      const auto add = [&](double y0, double y1, double z0, double z1) {
        w.addBox({0.05, 0.5 * (y1 - y0), 0.5 * (z1 - z0)},
                 Eigen::Isometry3d(Eigen::Translation3d(0, 0.5 * (y0 + y1), 0.5 * (z0 + z1))));
      };
      add(-big, hy - half_hole, -big, big);
      add(hy + half_hole, big, -big, big);
      add(hy - half_hole, hy + half_hole, -big, hz - half_hole);
      add(hy - half_hole, hy + half_hole, hz + half_hole, big);
      if (!open)
        add(hy - half_hole, hy + half_hole, hz - half_hole, hz + half_hole);
    };
    const Eigen::Vector3d from(-0.6, centre(rng), centre(rng)), to(0.6, centre(rng), centre(rng));
    CollisionWorld open_world;
    wall(open_world, true);
    const CorridorSearch search = findCorridor(open_world, from, to, box, settings);
    ASSERT_EQ(search.outcome, CorridorOutcome::kFound) << toString(search.outcome);
    const Corridor& c = *search.corridor;
    expectClearance(open_world, c, settings);
    // It crosses the wall's plane inside the hole.
    bool crossed = false;
    for (double s = 0.0; s < c.length(); s += 0.005) {
      const Eigen::Vector3d p = c.at(s), q = c.at(s + 0.005);
      if (p.x() <= 0.0 && q.x() > 0.0) {
        crossed = true;
        EXPECT_LT(std::abs(p.y() - hy), half_hole);
        EXPECT_LT(std::abs(p.z() - hz), half_hole);
      }
    }
    EXPECT_TRUE(crossed);

    CollisionWorld sealed_world;
    wall(sealed_world, false);
    const CorridorSearch none = findCorridor(sealed_world, from, to, box, settings);
    EXPECT_FALSE(none.corridor);
    EXPECT_EQ(none.outcome, CorridorOutcome::kNoPassage) << toString(none.outcome);
  }
}

// A wall of no thickness (an open mesh, as walls in COLLADA files are): cells far wider than
// the clearance still never step through it, diagonally or straight, for the free balls around
// two cells' centres must cover the move between them.
TEST(CorridorSearch, CellsWiderThanTheClearanceStepThroughNoThinWall) {
  CollisionWorld world;
  TriangleMesh wall;
  wall.V.resize(4, 3);
  wall.V << 0, -2, -2, 0, 2, -2, 0, 2, 2, 0, -2, 2;
  wall.F.resize(2, 3);
  wall.F << 0, 1, 2, 0, 2, 3;
  world.addMesh(wall, Eigen::Isometry3d::Identity());
  CorridorSettings settings;
  settings.min_clearance = 0.02;
  settings.cell = 0.1;
  const Eigen::AlignedBox3d box(Eigen::Vector3d(-1.03, -1, -1), Eigen::Vector3d(1, 1, 1));
  const CorridorSearch search =
      findCorridor(world, {-0.5, 0.1, 0}, {0.5, -0.2, 0.3}, box, settings);
  EXPECT_FALSE(search.corridor);
  EXPECT_EQ(search.outcome, CorridorOutcome::kNoPassage) << toString(search.outcome);
}

// A box of kilometres at the default cell would be 10^16 cells: the grid widens its cells to
// stay within kMaxGridCells and still joins two points in open space.
TEST(CorridorSearch, AHugeBoxGetsWiderCellsNotAHugeGrid) {
  CollisionWorld world;
  world.addSphere(100.0, Eigen::Isometry3d::Identity());
  const CorridorSettings settings = CorridorSettings::forClearance(0.05);
  const Eigen::AlignedBox3d box(Eigen::Vector3d::Constant(-5000), Eigen::Vector3d::Constant(5000));
  const CorridorSearch search = findCorridor(world, {-3000, 0, 0}, {3000, 0, 0}, box, settings);
  ASSERT_EQ(search.outcome, CorridorOutcome::kFound) << toString(search.outcome);
  // Round the sphere, not through it.
  for (double s = 0.0; s <= search.corridor->length(); s += 1.0)
    EXPECT_GT(search.corridor->at(s).norm(), 100.0);
}

TEST(CorridorSearch, SaysWhenAnEndHasNoRoomOrTheBudgetOrTimeRanOut) {
  CollisionWorld world;
  world.addSphere(0.3, Eigen::Isometry3d::Identity());
  CorridorSettings settings;
  settings.min_clearance = 0.05;
  settings.cell = 0.05;
  const Eigen::AlignedBox3d box(Eigen::Vector3d(-1, -1, -1), Eigen::Vector3d(1, 1, 1));
  const Eigen::Vector3d from(-0.8, 0, 0), to(0.8, 0, 0);
  EXPECT_EQ(findCorridor(world, Eigen::Vector3d::Zero(), to, box, settings).outcome,
            CorridorOutcome::kBlockedEnd);
  CorridorSettings tight = settings;
  tight.max_cells = 10;
  EXPECT_EQ(findCorridor(world, from, to, box, tight).outcome, CorridorOutcome::kCellBudget);
  // The goal in a sealed box: the whole free space is searched, thousands of cells, so the
  // stop condition is asked on the way.
  CollisionWorld sealed;
  const Eigen::Vector3d goal(0.6, 0, 0);
  for (int a = 0; a < 3; ++a)
    for (const double side : {-1.0, 1.0}) {
      Eigen::Vector3d half = Eigen::Vector3d::Constant(0.2), at = goal;
      half[a] = 0.02;
      at[a] += side * 0.2;
      sealed.addBox(half, Eigen::Isometry3d(Eigen::Translation3d(at)));
    }
  EXPECT_EQ(findCorridor(sealed, from, goal, box, settings).outcome, CorridorOutcome::kNoPassage);
  EXPECT_EQ(findCorridor(sealed, from, goal, box, settings, [] { return true; }).outcome,
            CorridorOutcome::kStopped);
  EXPECT_EQ(findCorridor(world, from, to, box, settings).outcome, CorridorOutcome::kFound);
}

}  // namespace
}  // namespace defvol
