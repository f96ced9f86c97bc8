// The quasi-static planner end to end on the small scenario: every dense state re-checked from
// scratch, determinism, a sealed goal, invalid starts and goals, and the success rate over
// several seeds (as OMPL's own planner tests do).

#include <gtest/gtest.h>

#include <random>

#include "app/plan_output.h"
#include "app/scenario_loader.h"
#include "app/scenario_world.h"
#include "planning/planner.h"
#include "planning/workspace_corridor.h"
#include "sim/shape_checks.h"

namespace defvol::app {
namespace {

Scenario load(const std::string& path) {
  Result<Scenario> r = loadScenario(path);
  if (!r.ok()) {
    ADD_FAILURE() << r.error().message;
    std::abort();
  }
  return std::move(r).value();
}

Scenario smallPost() {
  return load(std::string(SCENARIO_DIR) + "/small_post.yaml");
}

/// The scenario's settings with a time limit far beyond what the small scenario needs, so that
/// a slow build (the sanitizers) reaches the same, seed-determined result.
PlannerSettings generous(PlannerSettings s) {
  s.time_limit = 600.0;
  return s;
}

PlanResult planScenario(const Scenario& sc, const PlannerSettings& settings) {
  CollisionWorld world;
  addObstacles(sc, world);
  return plan(planningProblem(sc), world, settings);
}

// Every dense state of a solved plan, re-checked with fresh objects: nothing shared with the
// planner's caches or workspaces.
void expectPathHoldsUp(const Scenario& sc, const PlanResult& r) {
  ASSERT_EQ(r.report.status, PlanStatus::kSolved) << r.report.message;
  ASSERT_GE(r.path.size(), 2u);

  const Lattice lattice = Lattice::create(sc.object).value();
  CollisionWorld world;
  addObstacles(sc, world);
  world.setLattice(lattice);
  ShapeSolver solver(lattice, SolverSettings{});
  const auto& sp = lattice.spacing();
  const double bound = sc.planner.resolution * std::min({sp[0], sp[1], sp[2]});
  std::mt19937 noise_rng(7);
  std::uniform_real_distribution<double> noise(-0.01 * sp[1], 0.01 * sp[1]);

  // The path starts at the start and ends at the goal.
  const auto& first = r.path.front().configuration.constraint;
  const auto& last = r.path.back().configuration.constraint;
  EXPECT_DOUBLE_EQ(first.x, sc.start.constraint.x);
  EXPECT_DOUBLE_EQ(last.x, sc.goal.constraint.x);
  EXPECT_DOUBLE_EQ(last.theta, sc.goal.constraint.theta);

  for (size_t k = 0; k < r.path.size(); ++k) {
    SCOPED_TRACE("state " + std::to_string(k));
    const PathState& s = r.path[k];
    // An equilibrium: re-minimized from a perturbed copy of its shape, the solver returns to
    // it — within a tenth of the path's own step bound — and finds it stable.
    Positions start = s.shape;
    for (Eigen::Index i = 0; i < start.size(); ++i)
      start.data()[i] += noise(noise_rng);
    const SolveResult again = solver.solve(s.configuration.constraint.fixedMasses(lattice), start);
    ASSERT_TRUE(again.converged()) << toString(again.status);
    EXPECT_LT((again.positions - s.shape).rowwise().norm().maxCoeff(), 0.1 * bound);
    EXPECT_NEAR(again.energy, s.energy, 1e-6 * std::max(1.0, s.energy));

    const ShapeReport shape = checkShape(lattice, s.shape);
    EXPECT_TRUE(shape.valid(sc.limits))
        << "strain " << shape.strain_max << ", inverted " << shape.inverted_cells;
    world.updateLattice(s.shape, s.configuration.pose);
    EXPECT_FALSE(world.inCollision(sc.clearance));
    if (k > 0) {
      const PathState& p = r.path[k - 1];
      EXPECT_LE(maxMassMotion(p.shape, p.configuration.pose, s.shape, s.configuration.pose),
                bound * (1.0 + 1e-12));
    }
  }
  // Smoothing never makes the path longer or its energy higher.
  EXPECT_LE(r.report.length, r.report.length_before_smoothing);
  EXPECT_LE(r.report.max_energy, r.report.max_energy_before_smoothing * (1.0 + 1e-9));
  EXPECT_GE(r.report.min_clearance, sc.clearance);
}

TEST(Planner, SmallScenarioPathHoldsUpWhenRecheckedFromScratch) {
  const Scenario sc = smallPost();
  expectPathHoldsUp(sc, planScenario(sc, generous(sc.planner)));
}

// The paper's hardest scene end to end: a free pipe down the L-shaped tunnel, which it can only
// pass bent (scenarios/l_hole.yaml). About half a minute in a Release build; the sanitizers
// make it ten times that, so their build leaves it out.
TEST(Planner, ThreadsTheLHole) {
#if defined(__SANITIZE_ADDRESS__)
  GTEST_SKIP() << "too slow under AddressSanitizer";
#endif
  const Scenario sc = load(std::string(SCENARIO_DIR) + "/l_hole.yaml");
  PlannerSettings settings = sc.planner;
  settings.seed = 3;
  const PlanResult r = planScenario(sc, settings);
  expectPathHoldsUp(sc, r);
  // It went through the tunnel: some state has the whole pipe inside the cube (below the plate,
  // x < 0.4). Neither leg holds the 0.6 m pipe straight, so that state rounds the corner.
  bool inside = false;
  for (const PathState& s : r.path) {
    const Eigen::Matrix3Xd X = s.configuration.pose * s.shape.transpose();
    inside = inside || (X.row(2).maxCoeff() < 0.40 && X.row(0).maxCoeff() < 0.40);
  }
  EXPECT_TRUE(inside);
  EXPECT_GT(r.report.stats.deformations_laid_valid, 0);
}

TEST(Planner, SameSeedSameBytesDifferentSeedRuns) {
  Scenario sc = smallPost();
  const PlannerSettings settings = generous(sc.planner);
  const std::string a = pathJson(sc, settings, planScenario(sc, settings)).dump();
  const std::string b = pathJson(sc, settings, planScenario(sc, settings)).dump();
  EXPECT_EQ(a, b);
  PlannerSettings other = settings;
  other.seed = 99;
  const PlanResult c = planScenario(sc, other);
  EXPECT_EQ(c.report.status, PlanStatus::kSolved);
}

TEST(Planner, SealedGoalEndsWithNoPathWithinTheTimeLimit) {
  const Scenario sc = load(std::string(TEST_DATA_DIR) + "/scenarios/sealed_goal.yaml");
  PlannerSettings settings = sc.planner;
  // Room for the corridor search, which finds none after searching the whole workspace (0.2 s;
  // over 1 s under the sanitizers), and for a roadmap after it.
  settings.time_limit = 5.0;
  const PlanResult r = planScenario(sc, settings);
  EXPECT_EQ(r.report.status, PlanStatus::kNoPath);
  EXPECT_TRUE(r.path.empty());
  // Stops at the limit, give or take one local plan.
  EXPECT_LT(r.report.seconds, settings.time_limit + 2.0);
  EXPECT_GT(r.report.nodes, 2u);
}

TEST(Planner, InvalidStartOrGoalIsReportedBeforePlanning) {
  const Scenario sc = smallPost();
  PlanningProblem problem = planningProblem(sc);
  CollisionWorld world;
  addObstacles(sc, world);

  PlanningProblem in_post = problem;
  in_post.start.constraint = {0.375, 0.14, 0.0, 35 * M_PI / 180, 0.0};
  PlanResult r = plan(in_post, world, sc.planner);
  EXPECT_EQ(r.report.status, PlanStatus::kInvalidStart);
  EXPECT_NE(r.report.message.find("the start is not valid"), std::string::npos);
  EXPECT_NE(r.report.message.find("overlaps an obstacle"), std::string::npos) << r.report.message;
  EXPECT_EQ(r.report.nodes, 0u);

  PlanningProblem stretched = problem;
  stretched.goal.constraint = {0.46, 0.0, 0.0, 0.0, 0.0};  // 2 % longer than the pipe
  stretched.limits.strain = 0.01;
  r = plan(stretched, world, sc.planner);
  EXPECT_EQ(r.report.status, PlanStatus::kInvalidGoal);
  EXPECT_NE(r.report.message.find("the goal is not valid: its strain"), std::string::npos)
      << r.report.message;
}

TEST(Planner, SolvesTheSmallScenarioForMostSeeds) {
  const Scenario sc = smallPost();
  int solved = 0;
  constexpr int kSeeds = 6;
  for (int seed = 1; seed <= kSeeds; ++seed) {
    PlannerSettings settings = sc.planner;
    settings.seed = static_cast<std::uint64_t>(seed);
    settings.time_limit = 120.0;  // each seed takes a few seconds; ten times that under ASan
    solved += planScenario(sc, settings).report.status == PlanStatus::kSolved ? 1 : 0;
  }
  EXPECT_GE(solved, kSeeds - 1);
}

// The L-hole can be passed with bending inside the limits: a hand-made chain of configurations
// from the start, down the vertical leg, around the corner and out, each consecutive pair joined
// by the local planner directly. (Finding such configurations by sampling is what the planner
// still fails to do in l_hole's time budget.)
TEST(Planner, TheLHoleIsPassableWithBending) {
  const Scenario sc = load(std::string(SCENARIO_DIR) + "/l_hole.yaml");
  const Lattice lattice = Lattice::create(sc.object).value();
  CollisionWorld world;
  addObstacles(sc, world);
  PlanningContext ctx(lattice, planningProblem(sc), world, sc.planner);
  const double deg = M_PI / 180.0;
  const auto at = [&](PipeConstraint c, Eigen::Vector3d p, double pitch) {
    Configuration cfg;
    cfg.constraint = c;
    cfg.pose.linear() = Eigen::AngleAxisd(pitch * deg, Eigen::Vector3d::UnitY()).toRotationMatrix();
    cfg.pose.translation() = p;
    return cfg;
  };
  const PipeConstraint rest = PipeConstraint::rest(lattice);
  const std::vector<Configuration> chain = {
      sc.start,
      at(rest, {0, 0, 0.75}, 90),                                  // hanging in the vertical leg
      at({0.359, 0, 0.359, 0, 90 * deg}, {-0.075, 0, 0.284}, 90),  // B turned into the corner
      at({0.275, 0, 0.443, 0, 90 * deg}, {-0.075, 0, 0.2}, 90),    // B along the horizontal leg
      at({0.45, 0, 0.38, 0, 50 * deg}, {0, 0, 0.04}, 45),          // A at the corner
      at(rest, {-0.05, 0, 0}, 0),                                  // straight in the horizontal leg
      sc.goal};
  for (size_t k = 0; k + 1 < chain.size(); ++k) {
    SCOPED_TRACE("segment " + std::to_string(k));
    const Deformation from = ctx.deformation(chain[k].constraint);
    ASSERT_TRUE(from.valid()) << toString(from.verdict);
    ASSERT_TRUE(ctx.collisionFree(from.shape, chain[k].pose));
    const Positions end = ctx.deformation(chain[k + 1].constraint).shape;
    const LocalPlan plan = planLocally(ctx, chain[k], from, chain[k + 1], &end);
    EXPECT_TRUE(plan.valid()) << toString(plan.rejection) << " at t = " << plan.reached;
  }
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

TEST(Corridor, ThreadsTheLHole) {
  const Scenario sc = load(std::string(SCENARIO_DIR) + "/l_hole.yaml");
  CollisionWorld world;
  addObstacles(sc, world);
  CorridorSettings settings;
  settings.min_clearance = 0.5 * std::hypot(0.04, 0.04) + sc.clearance;
  settings.cell = settings.min_clearance;
  const Eigen::Vector3d from(0, 0, 0.8), to(0.85, 0, 0);  // start's and goal's centroids
  const Eigen::AlignedBox3d box(Eigen::Vector3d(-1.2, -1.2, -0.9), Eigen::Vector3d(1.2, 1.2, 1.8));
  const std::optional<Corridor> c = findCorridor(world, from, to, box, settings);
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
  // The goal sealed inside the cube: no corridor.
  EXPECT_FALSE(findCorridor(world, from, Eigen::Vector3d(-0.3, 0.3, -0.3), box, settings));
}

}  // namespace
}  // namespace defvol::app
