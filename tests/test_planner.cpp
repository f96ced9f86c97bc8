// The quasi-static planner end to end on the small scenario: every dense state re-checked from
// scratch, determinism, a sealed goal, invalid starts and goals, and the success rate over
// several seeds (as OMPL's own planner tests do).

#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "output/path_file.h"
#include "planning/corridor/corridor_guide.h"
#include "planning/corridor/grid_search.h"
#include "planning/path_recheck.h"
#include "planning/planner.h"
#include "planning/planner_algorithms.h"
#include "scenario/scenario_loader.h"
#include "scenario/scenario_world.h"
#include "solve/shape_checks.h"
#include "tests/load_scenario_or_abort.h"

namespace defvol {
namespace {

Scenario load(const std::string& path) {
  return loadOrAbort(path);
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

// Every dense state of a solved plan, re-checked with fresh objects (path_recheck.h): nothing
// shared with the planner's caches or workspaces.
void expectPathHoldsUp(const Scenario& sc, const PlanResult& r) {
  ASSERT_EQ(r.report.status, PlanStatus::kSolved) << r.report.message;
  CollisionWorld world;
  addObstacles(sc, world);
  const std::vector<std::string> problems =
      recheckPath(sc.problem, world, r.report.step_bound, r.path).problems;
  EXPECT_TRUE(problems.empty()) << problems.size() << " problem(s), the first: " << problems[0];
  // Smoothing never makes the path longer or its energy higher.
  EXPECT_LE(r.report.length, r.report.length_before_smoothing);
  EXPECT_LE(r.report.max_energy, r.report.max_energy_before_smoothing * (1.0 + 1e-9));
  EXPECT_GE(r.report.min_clearance, sc.problem.clearance);
}

TEST(Planner, SmallScenarioPathHoldsUpWhenRecheckedFromScratch) {
  const Scenario sc = smallPost();
  expectPathHoldsUp(sc, planScenario(sc, generous(sc.planner)));
}

// The re-check finds what is wrong with a broken copy of a good path: a state whose shape is not
// its equilibrium, a state moved away from its neighbours, a path cut short of the goal.
TEST(Planner, RecheckFindsAShapeOffEquilibriumAJumpAndAMissingGoal) {
  const Scenario sc = smallPost();
  const PlanResult r = planScenario(sc, generous(sc.planner));
  ASSERT_EQ(r.report.status, PlanStatus::kSolved) << r.report.message;
  ASSERT_GE(r.path.size(), 4u);
  const double bound = r.report.step_bound;
  EXPECT_EQ(bound, stepBound(sc.problem.object.spacing, sc.planner.resolution));
  const auto problems = [&](const std::vector<PathState>& path) {
    CollisionWorld world;
    addObstacles(sc, world);
    return recheckPath(sc.problem, world, bound, path).problems;
  };
  {
    CollisionWorld world;
    addObstacles(sc, world);
    const PathRecheck good = recheckPath(sc.problem, world, bound, r.path);
    ASSERT_TRUE(good.holdsUp()) << good.problems[0];
    EXPECT_TRUE(good.marginal.empty()) << good.marginal[0];  // far from any snap-through
  }
  const size_t k = r.path.size() / 2;
  const std::string state = "state " + std::to_string(k) + " of ";

  std::vector<PathState> bent = r.path;
  bent[k].shape(bent[k].shape.rows() / 2, 1) += 0.5 * bound;  // one mass off, within the step
  ASSERT_FALSE(problems(bent).empty());
  EXPECT_NE(problems(bent)[0].find(state), std::string::npos) << problems(bent)[0];
  EXPECT_NE(problems(bent)[0].find("not an equilibrium"), std::string::npos) << problems(bent)[0];

  std::vector<PathState> jump = r.path;
  jump[k].configuration.pose.translation().z() += 3.0 * bound;
  int jumps = 0;  // into state k and out of it (moved, it may also come near the post)
  for (const std::string& p : problems(jump))
    jumps += p.find("beyond the bound") != std::string::npos;
  EXPECT_EQ(jumps, 2);

  std::vector<PathState> cut(r.path.begin(), r.path.end() - 1);
  ASSERT_EQ(problems(cut).size(), 1u);
  EXPECT_EQ(problems(cut)[0], "the path does not end at the goal");
}

// The paper's hardest scene end to end: a free pipe down the L-shaped tunnel, which it can only
// pass bent (scenarios/l_hole.yaml). About half a minute in a Release build; the sanitizers
// make it ten times that, so their build leaves it out.
TEST(Planner, ThreadsTheLHole) {
#if defined(__SANITIZE_ADDRESS__)  // GCC's
  GTEST_SKIP() << "too slow under AddressSanitizer";
#elif defined(__has_feature)  // clang's
#if __has_feature(address_sanitizer)
  GTEST_SKIP() << "too slow under AddressSanitizer";
#endif
#endif
  const Scenario sc = load(std::string(SCENARIO_DIR) + "/l_hole.yaml");
  PlannerSettings settings = sc.planner;
  settings.seed = 2;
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
  EXPECT_GT(r.report.stats.sampling.deformations_laid_valid, 0);
}

// A roadmap asks for some motions more than once (small_post seed 2: twice); a motion rejected
// for good (between two nodes, for any reason but the time limit) is answered from its verdict
// and never checked again, with one thread as with two.
TEST(Planner, NoMotionIsCheckedAgainAfterADefiniteRejection) {
  const Scenario sc = smallPost();
  PlannerSettings settings = generous(sc.planner);
  settings.seed = 2;
  for (int threads : {1, 2}) {
    settings.threads = threads;
    const PlanResult r = planScenario(sc, settings);
    ASSERT_EQ(r.report.status, PlanStatus::kSolved) << r.report.message;
    EXPECT_GT(r.report.stats.edges.cached, 0) << threads << " threads";
    EXPECT_EQ(r.report.stats.edges.retried, 0) << threads << " threads";
  }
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

// Edge checks on worker threads change the time, never the plan: the same path.json bytes for
// one, two and four threads, on a free pipe (small_post) and an anchored cable (cable_frame), one
// test each so that ctest -j runs them side by side. cable_frame plans with seed 3, which solves
// in 0.7 s (Release): its own seed 1 took 4.2 s, and this test ran 5 minutes under ASan. It is
// about thread counts, not a hard plan. The name matches tools/test.sh --tsan, which runs these
// under ThreadSanitizer.
struct ThreadsCase {
  const char* scenario;
  std::uint64_t seed;  ///< 0: the scenario's
};

class PlannerThreads : public ::testing::TestWithParam<ThreadsCase> {};

TEST_P(PlannerThreads, SameBytesForOneTwoAndFourThreads) {
  const std::string name = GetParam().scenario;
  const Scenario sc = load(std::string(SCENARIO_DIR) + "/" + name + ".yaml");
  PlannerSettings settings = generous(sc.planner);
  if (GetParam().seed != 0)
    settings.seed = GetParam().seed;
  const PlanResult one = planScenario(sc, settings);
  ASSERT_EQ(one.report.status, PlanStatus::kSolved) << one.report.message;
  const std::string bytes = pathJson(sc, settings, one).dump();
  for (int threads : {2, 4}) {
    settings.threads = threads;
    const PlanResult r = planScenario(sc, settings);
    EXPECT_EQ(r.report.stats.parallel.threads, threads);
    EXPECT_EQ(r.report.nodes, one.report.nodes);
    EXPECT_EQ(r.report.edges, one.report.edges);
    // Edges checked ahead and dropped are counted apart, so the verdicts are one thread's.
    EXPECT_EQ(r.report.stats.edges.tried, one.report.stats.edges.tried);
    EXPECT_EQ(r.report.stats.edges.valid, one.report.stats.edges.valid);
    EXPECT_EQ(r.report.stats.edges.rejected, one.report.stats.edges.rejected);
    EXPECT_EQ(r.report.stats.edges.cached, one.report.stats.edges.cached);
    EXPECT_EQ(r.report.stats.edges.retried, 0);
    EXPECT_EQ(pathJson(sc, settings, r).dump(), bytes) << threads << " threads";
    if (threads == 4)
      expectPathHoldsUp(sc, r);
  }
}

INSTANTIATE_TEST_SUITE_P(Scenarios, PlannerThreads,
                         ::testing::Values(ThreadsCase{"small_post", 0},
                                           ThreadsCase{"cable_frame", 3},
                                           ThreadsCase{"bending/rod_coil", 0}),
                         [](const ::testing::TestParamInfo<ThreadsCase>& c) {
                           std::string name = c.param.scenario;
                           std::replace(name.begin(), name.end(), '/', '_');
                           return name;
                         });

// Every OMPL planner plans through the same space, sampler, validity checker and continuation
// validator: each one's path holds up from scratch, and its seed alone decides the path (two runs
// in one process give the same bytes).
class PlannerAlgorithms : public ::testing::TestWithParam<PlannerAlgorithm> {};

TEST_P(PlannerAlgorithms, PathHoldsUpAndRepeatsItsBytes) {
  const Scenario sc = smallPost();
  PlannerSettings settings = generous(sc.planner);
  settings.algorithm = GetParam();
  const PlanResult r = planScenario(sc, settings);
  expectPathHoldsUp(sc, r);
  // KPIECE's cell chooser and BIT*'s graph keep private generators that OMPL seeds from a
  // process-wide sequence: a second run in one process draws other numbers (each `defvol plan`
  // process repeats itself). The others are reseeded from the run's seed.
  if (GetParam() != PlannerAlgorithm::kKPIECE && GetParam() != PlannerAlgorithm::kBITstar) {
    EXPECT_EQ(pathJson(sc, settings, r).dump(),
              pathJson(sc, settings, planScenario(sc, settings)).dump());
  }
}

INSTANTIATE_TEST_SUITE_P(Ompl, PlannerAlgorithms,
                         ::testing::Values(PlannerAlgorithm::kLazyPRM,
                                           PlannerAlgorithm::kRRTConnect, PlannerAlgorithm::kKPIECE,
                                           PlannerAlgorithm::kBiEST, PlannerAlgorithm::kBITstar),
                         [](const auto& param) { return std::string(toString(param.param)); });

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

// A rod that must end on a coil's curved axis, where no straight rod fits (bending/rod_coil):
// the goal's own track, its arc continued round the coil and out of the mouth, is a passage the
// roadmap takes as one chain. Solved well within its limit, the path holding up when rechecked.
TEST(Planner, FeedsARodIntoACoilAlongItsGoalsOwnArc) {
  const Scenario sc = load(std::string(SCENARIO_DIR) + "/bending/rod_coil.yaml");
  PlannerSettings settings = generous(sc.planner);
  const PlanResult r = planScenario(sc, settings);
  expectPathHoldsUp(sc, r);
  const PassageCounts& p = r.report.stats.passages;
  EXPECT_GT(p.tracks, 0);
  EXPECT_GT(p.states_free, 0);
  EXPECT_GT(p.runs, 0);
  // Without passages the same roadmap does not get there in a few seconds.
  settings.passages = 0;
  settings.time_limit = 5.0;
  EXPECT_EQ(planScenario(sc, settings).report.status, PlanStatus::kNoPath);
}

// A hose round a U-bend in a duct (bending/hose_u_bend): the goal's own track, drawn straight
// out of the first mouth, is the passage. Its fits turn B's axis through ±180° as the U opens
// (θ on a circle: −176° to 180° is 4°) and move face A across the duct to centre the hose in
// it; with either missing the chain broke at one state and no path was found in 120 s.
TEST(Planner, DrawsAHoseRoundAUBendAlongItsGoalsOwnTrack) {
  const Scenario sc = load(std::string(SCENARIO_DIR) + "/bending/hose_u_bend.yaml");
  const PlanResult r = planScenario(sc, generous(sc.planner));
  expectPathHoldsUp(sc, r);
  const PassageCounts& p = r.report.stats.passages;
  EXPECT_GT(p.fitted_free, 0);
  EXPECT_GT(p.runs, 0);
}

// A cable woven through a rack (bending/cable_weave): face B led along its threading route,
// through the first window, behind the middle post and back through the second, the cable's
// equilibrium following it on one branch. B's corridor runs 0.32 m straight in front of the
// rack; the threading route, 1.83 m, is the way the goal's shape goes.
TEST(Planner, WeavesAnAnchoredCableThroughARackAlongFaceBsThreadingRoute) {
  const Scenario sc = load(std::string(SCENARIO_DIR) + "/bending/cable_weave.yaml");
  const PlanResult r = planScenario(sc, generous(sc.planner));
  expectPathHoldsUp(sc, r);
  const PassageCounts& p = r.report.stats.passages;
  EXPECT_GT(p.threaded, 0);
  EXPECT_GT(p.runs, 0);
  // The path goes behind the middle post: some state has B behind the rack's plane.
  bool behind = false;
  for (const PathState& s : r.path)
    behind = behind || (*sc.problem.anchor * s.configuration.constraint.centre()).y() > 0.05;
  EXPECT_TRUE(behind);
}

// A bent goal's centroid can lie outside the shape, in the wall its legs straddle (the U in
// hose_u_bend's duct has it in the septum): the corridor then runs to the mid-point of its
// centre line instead, and is found.
TEST(Planner, TheCorridorReachesABentGoalWhoseCentroidIsInAWall) {
  const Scenario sc = load(std::string(SCENARIO_DIR) + "/bending/hose_u_bend.yaml");
  const Lattice lattice = Lattice::create(sc.problem.object).value();
  CollisionWorld world;
  addObstacles(sc, world);
  PlanningContext ctx(lattice, sc.problem, world, sc.planner);
  const GuideSearch search = corridorGuide(ctx, {});
  EXPECT_EQ(search.stats.outcome, "found");
  EXPECT_GT(search.stats.length, 1.0);
}

// The corridor keeps to face A's bounds: where the only way round a wall is under it, below
// the bounds, the search says there is no passage. With the bounds let down the same search
// finds the way under.
TEST(Planner, CorridorKeepsToTheBoundsOfFaceA) {
  Scenario sc = load(std::string(TEST_DATA_DIR) + "/scenarios/wall_open_below.yaml");
  PlannerSettings settings = sc.planner;
  const PlanResult bounded = planScenario(sc, settings);
  EXPECT_EQ(bounded.report.status, PlanStatus::kNoPath);
  EXPECT_EQ(bounded.report.stats.corridor.outcome, "no_passage");
  sc.problem.bounds.position_min.z() = -0.5;
  settings.corridor_fraction = 0.5;
  const PlanResult let_down = planScenario(sc, settings);
  EXPECT_EQ(let_down.report.stats.corridor.outcome, "found");
  EXPECT_GT(let_down.report.stats.corridor.length, 0.8);
}

TEST(Planner, InvalidStartOrGoalIsReportedBeforePlanning) {
  const Scenario sc = smallPost();
  PlanningProblem problem = sc.problem;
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
  const Lattice lattice = Lattice::create(sc.problem.object).value();
  CollisionWorld world;
  addObstacles(sc, world);
  PlanningContext ctx(lattice, sc.problem, world, sc.planner);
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
      sc.problem.start,
      at(rest, {0, 0, 0.75}, 90),                                  // hanging in the vertical leg
      at({0.359, 0, 0.359, 0, 90 * deg}, {-0.075, 0, 0.284}, 90),  // B turned into the corner
      at({0.275, 0, 0.443, 0, 90 * deg}, {-0.075, 0, 0.2}, 90),    // B along the horizontal leg
      at({0.45, 0, 0.38, 0, 50 * deg}, {0, 0, 0.04}, 45),          // A at the corner
      at(rest, {-0.05, 0, 0}, 0),                                  // straight in the horizontal leg
      sc.problem.goal};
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

// A pipe held by face B while it bends (interpolate holds a face that nearly stays) swings face
// A round it: A can leave the position bounds between two states that are both inside them. The
// continuation turns such a motion down (out_of_bounds), and takes it once the bounds hold it.
TEST(Planner, AMotionWhoseFaceASwingsOutOfTheBoundsIsTurnedDown) {
  const Scenario sc = load(std::string(SCENARIO_DIR) + "/l_hole.yaml");
  const Lattice lattice = Lattice::create(sc.problem.object).value();
  const double L = lattice.length();
  PlanningProblem problem = sc.problem;
  // Straight, then bent a third of a turn, face B staying: A's way bulges off its chord. The
  // world is turned so that the chord lies along x, and the bulge is across it.
  Configuration straight, bent;
  straight.constraint = PipeConstraint::rest(lattice);
  bent.constraint = {0.55 * L, 0.55 * L, 0.0, 120 * kDegree, 0.0};
  const Eigen::Isometry3d b = Eigen::Isometry3d(Eigen::Translation3d(L, 0.0, 0.0));
  straight.pose = b * straight.constraint.faceB().inverse();
  bent.pose = b * bent.constraint.faceB().inverse();
  const Eigen::Vector3d chord = bent.pose.translation() - straight.pose.translation();
  const Eigen::Isometry3d turn(
      Eigen::AngleAxisd(-std::atan2(chord.y(), chord.x()), Eigen::Vector3d::UnitZ()));
  straight.pose = turn * straight.pose;
  bent.pose = turn * bent.pose;
  // The box the two A positions span, a millimetre more: A's arc round B leaves it.
  const Eigen::Vector3d low = straight.pose.translation().cwiseMin(bent.pose.translation());
  const Eigen::Vector3d high = straight.pose.translation().cwiseMax(bent.pose.translation());
  problem.bounds.position_min = low - Eigen::Vector3d(1e-3, 1e-3, 1.0);
  problem.bounds.position_max = high + Eigen::Vector3d(1e-3, 1e-3, 1.0);
  bool leaves = false;
  for (int k = 1; k < 20; ++k)
    leaves |= !problem.bounds.contains(
        Eigen::Vector3d(interpolate(straight, bent, k / 20.0).pose.translation()));
  ASSERT_TRUE(leaves);
  CollisionWorld world;  // nothing to hit
  for (const bool wide : {false, true}) {
    SCOPED_TRACE(wide ? "bounds round the swing" : "bounds of the ends");
    if (wide) {
      problem.bounds.position_min -= Eigen::Vector3d::Constant(L);
      problem.bounds.position_max += Eigen::Vector3d::Constant(L);
    }
    PlanningContext ctx(lattice, problem, world, sc.planner);
    const Deformation from = ctx.deformation(straight.constraint);
    const Deformation to = ctx.deformation(bent.constraint);
    ASSERT_TRUE(from.valid() && to.valid());
    const LocalPlan plan = planLocally(ctx, straight, from, bent, &to.shape);
    EXPECT_EQ(plan.rejection, wide ? Fault::kNone : Fault::kOutOfBounds)
        << toString(plan.rejection);
  }
}

// The straight motion from the L-hole's start to its goal (there a little compressed, so that
// the motion deforms) runs through the solid cube: the blend probe turns it down before any
// minimization, and without the probe the continuation finds the same collision after
// minimizing its way there. The chain above, every segment valid, passed
// the probe (it is on in the scenario's settings).
TEST(Planner, BlendProbeTurnsDownAMotionThroughTheSolidWithoutMinimizing) {
  const Scenario sc = load(std::string(SCENARIO_DIR) + "/l_hole.yaml");
  const Lattice lattice = Lattice::create(sc.problem.object).value();
  CollisionWorld world;
  addObstacles(sc, world);
  for (const bool probe : {true, false}) {
    SCOPED_TRACE(probe ? "probe on" : "probe off");
    PlannerSettings settings = sc.planner;
    settings.blend_probe = probe;
    PlanningContext ctx(lattice, sc.problem, world, settings);
    Configuration goal = sc.problem.goal;
    goal.constraint.x -= 0.01;
    const Deformation from = ctx.deformation(sc.problem.start.constraint);
    const Deformation to = ctx.deformation(goal.constraint);
    ASSERT_TRUE(to.valid()) << toString(to.verdict);
    ASSERT_TRUE(ctx.collisionFree(to.shape, goal.pose));
    EXPECT_TRUE(blendCollides(ctx, sc.problem.start, from.shape, goal, to.shape));
    const long before = ctx.work().minimizations;
    const LocalPlan plan = planLocally(ctx, sc.problem.start, from, goal, &to.shape);
    if (probe) {
      EXPECT_EQ(plan.rejection, Fault::kBlendCollides);
      EXPECT_EQ(ctx.work().minimizations, before);
      EXPECT_EQ(plan.reached, 0.0);
    } else {
      EXPECT_EQ(plan.rejection, Fault::kCollision);
      EXPECT_GT(ctx.work().minimizations, before);
    }
  }
}

// A rigid motion by conservative advancement is clear all the way, not only at the poses it
// checks: random motions of the L-hole's straight pipe past its cube, each sampled at a
// tenth of the step bound. Its recorded steps stay within the bound, and it checks a few
// times fewer poses than stepping by the bound does, with the same verdicts on these motions.
TEST(Planner, RigidMotionsByConservativeAdvancementAreClearAllTheWay) {
  const Scenario sc = load(std::string(SCENARIO_DIR) + "/l_hole.yaml");
  const Lattice lattice = Lattice::create(sc.problem.object).value();
  CollisionWorld world;
  addObstacles(sc, world);
  PlannerSettings stepping_settings = sc.planner;
  stepping_settings.conservative_advancement = false;
  PlanningContext ctx(lattice, sc.problem, world, sc.planner);
  PlanningContext stepping(lattice, sc.problem, world, stepping_settings);
  const Deformation shape = ctx.deformation(sc.problem.start.constraint);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> coordinate(-1.0, 1.0);
  const auto randomPose = [&](Configuration& c) {
    c.pose.translation() = Eigen::Vector3d(coordinate(rng), coordinate(rng), coordinate(rng) + 0.5);
    c.pose.linear() =
        Eigen::Quaterniond(coordinate(rng), coordinate(rng), coordinate(rng), coordinate(rng))
            .normalized()
            .toRotationMatrix();
  };
  long advancing_checks = 0, stepping_checks = 0;
  int valid = 0, collided = 0;
  for (int trial = 0; trial < 40; ++trial) {
    SCOPED_TRACE("trial " + std::to_string(trial));
    Configuration a = sc.problem.start, b = sc.problem.start;
    do
      randomPose(a);
    while (!ctx.collisionFree(shape.shape, a.pose));
    randomPose(b);
    const long before = ctx.work().collision_checks,
               stepping_before = stepping.work().collision_checks;
    const LocalPlan plan = planLocally(ctx, a, shape, b, nullptr);
    const LocalPlan stepped = planLocally(stepping, a, shape, b, nullptr);
    advancing_checks += ctx.work().collision_checks - before;
    stepping_checks += stepping.work().collision_checks - stepping_before;
    ASSERT_TRUE(plan.valid() || plan.rejection == Fault::kCollision) << toString(plan.rejection);
    EXPECT_EQ(plan.valid(), stepped.valid());
    (plan.valid() ? valid : collided) += 1;
    const double bound = ctx.stepBound();
    double t_before = 0.0;
    for (const double t : plan.steps) {
      EXPECT_LE(maxMassMotion(shape.shape, interpolate(a, b, t_before, false).pose, shape.shape,
                              interpolate(a, b, t, false).pose),
                bound * (1.0 + 1e-9));
      t_before = t;
    }
    const double dt =
        0.1 * bound / std::max(1e-12, maxMassMotion(shape.shape, a.pose, shape.shape, b.pose));
    for (double t = 0.0; t <= plan.reached; t += dt)
      ASSERT_TRUE(ctx.collisionFree(shape.shape, interpolate(a, b, t, false).pose)) << "t = " << t;
  }
  EXPECT_GT(valid, 5);
  EXPECT_GT(collided, 5);
  EXPECT_LT(3 * advancing_checks, stepping_checks);
}

}  // namespace
}  // namespace defvol
