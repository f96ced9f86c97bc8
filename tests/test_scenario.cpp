// Scenario files: the broken-file corpus and its messages, what the loader makes of a valid
// file (units, rotations, relative paths, defaults), the shipped scenarios (their start and goal
// are valid, their straight-line motions collide), and the project's meshes.

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <string>
#include <vector>

#include "body/initial_guess.h"
#include "broken_file_corpus.h"
#include "geometry/mesh_import.h"
#include "scenario/scenario_loader.h"
#include "scenario/scenario_world.h"
#include "solve/configuration_check.h"

namespace defvol {
namespace {

namespace fs = std::filesystem;

constexpr double kPi = 3.14159265358979323846;

std::vector<fs::path> yamlFiles(const fs::path& dir) {
  std::vector<fs::path> out;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.path().extension() == ".yaml")
      out.push_back(e.path());
  std::sort(out.begin(), out.end());
  return out;
}

// ---- the corpus -------------------------------------------------------------------------------

// Each file's first line is "# expect: LINE:COL: text": the error must be located there and
// contain the text.
TEST(BrokenScenarios, EachGivesItsMessageAtItsLocation) {
  const size_t files = test::expectCorpusMessages(fs::path(TEST_DATA_DIR) / "bad_scenarios",
                                                  [](const std::string& path) {
                                                    const Result<Scenario> r = loadScenario(path);
                                                    return r ? std::string() : r.error().message;
                                                  });
  EXPECT_GE(files, 25u);
}

// A mesh names other files (an OBJ's mtllib); one that is a FIFO would block the read forever.
// It is skipped as missing (materials do not matter here): this test would hang otherwise.
TEST(BrokenScenarios, AMeshNamingAFifoIsReadWithoutIt) {
  const fs::path dir = fs::temp_directory_path() / ("defvol_fifo_mtl_" + std::to_string(getpid()));
  fs::create_directories(dir);
  const fs::path fifo = dir / "materials.mtl";
  fs::remove(fifo);
  ASSERT_EQ(mkfifo(fifo.c_str(), 0600), 0);
  std::ofstream(dir / "tri.obj") << "mtllib materials.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n";
  const Result<ImportedMesh> mesh = loadMesh((dir / "tri.obj").string());
  ASSERT_TRUE(mesh.ok()) << mesh.error().message;
  EXPECT_EQ(mesh.value().mesh.F.rows(), 1);
  fs::remove_all(dir);
}

// 100 001 obstacles gave no answer in minutes: the list is refused at its key, before any is
// added to a collision world.
/// A small free scene up to its obstacle list, which the test appends.
const char* const kSceneBeforeObstacles = R"(
object: {lattice: [6, 3, 3], spacing: [0.05, 0.02, 0.02], material: {young: 1.0e6, poisson: 0.3}}
start: {constraint: rest, position: [0, 0, 0]}
goal: {constraint: rest, position: [0.5, 0, 0]}
bounds:
  constraint: {x: [0.1, 0.3], y: [-0.1, 0.1], z: [-0.1, 0.1], theta: [-90, 90], phi: [-45, 45]}
  position: {min: [-1, -1, -1], max: [1, 1, 1]}
obstacles:
)";

TEST(BrokenScenarios, TooManyObstaclesAreRefusedAtTheList) {
  std::string text = kSceneBeforeObstacles;
  for (int i = 0; i < 10001; ++i)
    text += "  - {box: [0.01, 0.01, 0.01], position: [" + std::to_string(i) + ", 5, 5]}\n";
  const Result<Scenario> r = parseScenario(text, "many.yaml");
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message.find("obstacles: 10001 obstacles, above the cap of 10000; expected "
                                   "fewer (merge small ones into one mesh), or a higher cap "
                                   "(caps.obstacles)"),
            std::string::npos)
      << r.error().message;
  // A scenario that needs more says so.
  const Result<Scenario> raised = parseScenario("caps: {obstacles: 10001}\n" + text, "many.yaml");
  EXPECT_TRUE(raised.ok()) << raised.error().message;
}

// Every cap refuses at its key with the cap and the key that raises it, and a scenario that
// sets the key higher is read: the masses, the triangles over all meshes, a mesh file's bytes.
TEST(BrokenScenarios, CapsSayWhatTheyAreAndTheKeyThatRaisesThem) {
  const std::string rest = std::string(kSceneBeforeObstacles) +
                           "  - {mesh: " + std::string(SCENARIO_DIR) +
                           R"(/../assets/l_hole_block.obj, position: [0, 3, 0]}
  - {mesh: )" + std::string(SCENARIO_DIR) +
                           R"(/../assets/l_hole_block.obj, position: [0, 6, 0]}
)";
  const Result<Scenario> plain = parseScenario(rest, "caps.yaml");
  ASSERT_TRUE(plain.ok()) << plain.error().message;
  const long block = static_cast<long>(plain.value().obstacles[0].mesh.F.rows());
  const struct {
    std::string caps, expected;
  } cases[] = {
      {"{masses: 53}",
       "2:19: object.lattice: 54 masses, above the cap of 53; expected fewer "
       "masses per axis, or a higher cap (caps.masses)"},
      {"{triangles: " + std::to_string(2 * block - 1) + "}",
       "10:5: obstacles[1]: the meshes so far hold " + std::to_string(2 * block) +
           " triangles, above the cap of " + std::to_string(2 * block - 1) +
           "; expected fewer (decimate the mesh"},
      {"{obstacles: 1}", "9:3: obstacles: 2 obstacles, above the cap of 1"},
  };
  for (const auto& c : cases) {
    const Result<Scenario> r = parseScenario("caps: " + c.caps + rest, "caps.yaml");
    ASSERT_FALSE(r.ok()) << c.caps;
    EXPECT_NE(r.error().message.find("caps.yaml:" + c.expected), std::string::npos)
        << r.error().message;
  }
  EXPECT_TRUE(parseScenario("caps: {masses: 54, triangles: " + std::to_string(2 * block) +
                                ", obstacles: 2}" + rest,
                            "caps.yaml")
                  .ok());
  // A mesh file over a megabyte (one triangle after a long comment) against a cap of one.
  const std::string big = testing::TempDir() + "/defvol_big_mesh.obj";
  std::ofstream(big) << "# " << std::string(1 << 20, 'x')
                     << "\nv 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n";
  const std::string one_mesh =
      rest.substr(0, rest.find("  - {mesh:")) + "  - {mesh: " + big + "}\n";
  ASSERT_TRUE(parseScenario(one_mesh, "caps.yaml").ok());
  const Result<Scenario> r = parseScenario("caps: {mesh_megabytes: 1}" + one_mesh, "caps.yaml");
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message.find("bytes, above the cap of 1048576 bytes; decimate it"),
            std::string::npos)
      << r.error().message;
  EXPECT_NE(r.error().message.find("raise the cap (scenario key caps.mesh_megabytes)"),
            std::string::npos);
  std::filesystem::remove(big);
}

// Valid YAML nested 10 000 deep was "YAML syntax error: bad file": now it says depth.
TEST(BrokenScenarios, NestingTooDeepIsSaidAsDepth) {
  const std::string text = "name: " + std::string(10000, '[') + std::string(10000, ']') + "\n";
  const Result<Scenario> r = parseScenario(text, "deep.yaml");
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message.find("levels deep"), std::string::npos) << r.error().message;
}

// A file saved with old Mac line endings (CR only) reads as the same file with LF, line numbers
// and all.
TEST(BrokenScenarios, CarriageReturnsAloneAreLineBreaks) {
  const std::string lf = "name: cr\nobject: {lattice: [4, 3, 3], size: [0.4, 0.04, 0.04]}\n";
  std::string cr = lf;
  std::replace(cr.begin(), cr.end(), '\n', '\r');
  const Result<Scenario> a = parseScenario(lf, "lf.yaml"), b = parseScenario(cr, "cr.yaml");
  ASSERT_FALSE(a.ok());  // no material: the same error at the same place in both
  ASSERT_FALSE(b.ok());
  EXPECT_EQ(a.error().message.substr(a.error().message.find(':')),
            b.error().message.substr(b.error().message.find(':')));
  EXPECT_NE(b.error().message.find("cr.yaml:2:"), std::string::npos) << b.error().message;
}

TEST(BrokenScenarios, MissingFileIsAnError) {
  const Result<Scenario> r = loadScenario("/nonexistent/scenario.yaml");
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message.find("not found"), std::string::npos);
}

// ---- what a valid file means ------------------------------------------------------------------

const char* kFreePipe = R"(
object:
  lattice: [6, 3, 3]
  spacing: [0.05, 0.02, 0.02]
  material: {lambda: 1.0e6, mu: 5.0e5}
obstacles:
  - mesh: ../../assets/window_frame.stl
    scale: [2, 1, 1]
    position: [1, 2, 3]
    quaternion: [0.7071067811865476, 0, 0, 0.7071067811865476]
  - box: [0.2, 0.4, 0.6]
    rpy: [0, 0, 90]
start:
  constraint: rest
  position: [0, 0, 1]
  rpy: [0, 90, 0]
goal:
  constraint: {x: 0.2, y: 0.05, theta: 30, phi: -10}
  position: [0.5, 0, 0]
bounds:
  constraint: {x: [0.1, 0.3], y: [-0.1, 0.1], z: [-0.1, 0.1], theta: [-90, 90], phi: [-45, 45]}
  position: {min: [-1, -1, -1], max: [1, 1, 1]}
)";

Scenario loadText(const std::string& text) {
  // A path under tests/data so that ../../assets resolves against the repository.
  const std::string path = std::string(TEST_DATA_DIR) + "/scenario.yaml";
  Result<Scenario> r = parseScenario(text, path);
  EXPECT_TRUE(r.ok()) << (r.ok() ? "" : r.error().message);
  return r.ok() ? std::move(r).value() : Scenario{};
}

TEST(ScenarioLoader, UnitsRotationsPathsAndDefaults) {
  const Scenario sc = loadText(kFreePipe);
  EXPECT_EQ(sc.name, "scenario");  // the file's stem when no name is given
  EXPECT_EQ(sc.kind, Scenario::Kind::kPlan);
  EXPECT_FALSE(sc.anchored());
  EXPECT_EQ(sc.problem.object.dims, (std::array<int, 3>{6, 3, 3}));
  EXPECT_DOUBLE_EQ(sc.problem.object.material.lambda, 1.0e6);
  EXPECT_DOUBLE_EQ(sc.problem.object.springs.zeta, 0.5);
  EXPECT_DOUBLE_EQ(sc.problem.limits.strain, ShapeLimits{}.strain);
  EXPECT_EQ(sc.planner.seed, 1u);

  ASSERT_EQ(sc.obstacles.size(), 2u);
  const Obstacle& mesh = sc.obstacles[0];
  EXPECT_EQ(mesh.kind, Obstacle::Kind::kMesh);
  EXPECT_TRUE(
      fs::equivalent(mesh.mesh_path, fs::path(TEST_DATA_DIR) / "../../assets/window_frame.stl"));
  EXPECT_GT(mesh.mesh.F.rows(), 0);
  EXPECT_EQ(mesh.scale, Eigen::Vector3d(2, 1, 1));
  EXPECT_TRUE(mesh.pose.translation().isApprox(Eigen::Vector3d(1, 2, 3)));
  // The quaternion (w, x, y, z) = (cos 45°, 0, 0, sin 45°) and rpy (0, 0, 90°) are both a quarter
  // turn about z: e_x → e_y.
  EXPECT_TRUE((mesh.pose.linear() * Eigen::Vector3d::UnitX()).isApprox(Eigen::Vector3d::UnitY()));
  EXPECT_TRUE(sc.obstacles[1].pose.linear().isApprox(mesh.pose.linear(), 1e-12));
  EXPECT_EQ(sc.obstacles[1].size, Eigen::Vector3d(0.2, 0.4, 0.6));

  // Roll-pitch-yaw in degrees: pitch 90° turns the pipe's +x to −z.
  EXPECT_TRUE((sc.problem.start.pose.linear() * Eigen::Vector3d::UnitX())
                  .isApprox(-Eigen::Vector3d::UnitZ(), 1e-12));
  EXPECT_DOUBLE_EQ(sc.problem.start.constraint.x, 0.25);  // rest: (nx − 1) lx
  EXPECT_NEAR(sc.problem.goal.constraint.theta, 30 * kPi / 180, 1e-15);
  EXPECT_NEAR(sc.problem.goal.constraint.phi, -10 * kPi / 180, 1e-15);
  EXPECT_DOUBLE_EQ(sc.problem.goal.constraint.z, 0.0);
  EXPECT_NEAR(sc.problem.bounds.constraint_max[3], kPi / 2, 1e-15);
  EXPECT_EQ(sc.problem.bounds.position_min, Eigen::Vector3d(-1, -1, -1));
}

TEST(ScenarioLoader, AnchoredConfigurationsTakeTheAnchorsPose) {
  std::string text = kFreePipe;
  const auto cut = [&](const std::string& what) {
    const size_t at = text.find(what);
    ASSERT_NE(at, std::string::npos) << what;
    text.erase(at, what.size());
  };
  cut("  position: [0, 0, 1]\n  rpy: [0, 90, 0]\n");
  cut("  position: [0.5, 0, 0]\n");
  cut("  position: {min: [-1, -1, -1], max: [1, 1, 1]}\n");
  text += "anchor:\n  position: [0.1, 0.2, 0.3]\n  rpy: [0, 0, 45]\n";
  const Scenario sc = loadText(text);
  ASSERT_TRUE(sc.anchored());
  EXPECT_TRUE(sc.problem.start.pose.isApprox(*sc.problem.anchor));
  EXPECT_TRUE(sc.problem.goal.pose.isApprox(*sc.problem.anchor));
  EXPECT_TRUE(sc.problem.anchor->translation().isApprox(Eigen::Vector3d(0.1, 0.2, 0.3)));
}

TEST(ScenarioLoader, PokedPlateHoldsTwoFacesAndMovesOneMass) {
  const Scenario sc = loadText(R"(
kind: shapes
object: {lattice: [5, 4, 3], size: [0.4, 0.3, 0.1], material: {young: 1.0e6, poisson: 0.3}}
shapes:
  - hold: [x-, x+]
    poke: {mass: [2, 1, 2], offset: [0, 0.01, -0.02]}
  - constraint: {x: 0.35}
)");
  ASSERT_EQ(sc.shapes.size(), 2u);
  const Lattice lattice = Lattice::create(sc.problem.object).value();
  const FixedMasses& fixed = sc.shapes[0].fixed;
  ASSERT_EQ(fixed.indices.size(), 2u * 4u * 3u + 1u);
  for (size_t r = 0; r + 1 < fixed.indices.size(); ++r) {
    const int i = lattice.coords(fixed.indices[r])[0];
    EXPECT_TRUE(i == 0 || i == 4);
    EXPECT_EQ(fixed.targets.row(static_cast<Eigen::Index>(r)),
              lattice.rest().row(fixed.indices[r]));
  }
  const int poked = lattice.index(2, 1, 2);
  EXPECT_EQ(fixed.indices.back(), poked);
  EXPECT_TRUE(fixed.targets.row(fixed.targets.rows() - 1)
                  .isApprox(lattice.rest().row(poked) + Eigen::RowVector3d(0, 0.01, -0.02)));
  EXPECT_EQ(sc.shapes[0].name, "shape 1");
  ASSERT_TRUE(sc.shapes[1].pipe.has_value());
  EXPECT_DOUBLE_EQ(sc.shapes[1].pipe->x, 0.35);

  // The harmonic start keeps every cell open even for a poke as deep as the spacing.
  FixedMasses deep = fixed;
  deep.targets.row(deep.targets.rows() - 1) =
      lattice.rest().row(poked) + Eigen::RowVector3d(0, 0, -0.05);
  const ShapeReport start = checkShape(lattice, initialShape(lattice, {"deep", deep, {}, {}}));
  EXPECT_EQ(start.inverted_cells, 0);
}

// ---- the shipped scenarios --------------------------------------------------------------------

struct Loaded {
  Scenario scenario;
  Lattice lattice;
};

Loaded loadShipped(const std::string& name) {
  Result<Scenario> r = loadScenario(std::string(SCENARIO_DIR) + "/" + name);
  if (!r.ok()) {
    ADD_FAILURE() << r.error().message;
    std::abort();
  }
  Lattice lattice = Lattice::create(r.value().problem.object).value();
  return {std::move(r).value(), std::move(lattice)};
}

/// Loads each scenario (names relative to scenarios/) and checks that its start and goal (or its
/// shapes) are valid, with at least the margin's clearance.
void expectEachLoadsAndIsValid(const std::vector<std::string>& names) {
  for (const std::string& name : names) {
    SCOPED_TRACE(name);
    const Loaded l = loadShipped(name);
    const Scenario& sc = l.scenario;
    CollisionWorld world;
    addObstacles(sc, world);
    world.setBody(l.lattice.cells(), l.lattice.rest());
    ShapeSolver solver(l.lattice, SolverSettings{});
    std::vector<std::pair<FixedMasses, Positions>> cases;
    std::vector<Eigen::Isometry3d> poses;
    if (sc.kind == Scenario::Kind::kPlan) {
      for (const Configuration* c : {&sc.problem.start, &sc.problem.goal}) {
        cases.emplace_back(c->constraint.fixedMasses(l.lattice),
                           hermiteGuess(l.lattice, c->constraint));
        poses.push_back(c->pose);
      }
    } else {
      for (const ShapeCase& s : sc.shapes) {
        cases.emplace_back(s.fixed, initialShape(l.lattice, s));
        poses.push_back(Eigen::Isometry3d::Identity());
      }
    }
    for (size_t i = 0; i < cases.size(); ++i) {
      const ConfigurationReport r =
          checkConfiguration(solver, cases[i].first, cases[i].second, poses[i], &world,
                             sc.problem.limits, sc.problem.clearance, 1.0);
      std::string why;
      for (const auto& p : r.verdict.reasons)
        why += p + "; ";
      EXPECT_TRUE(r.valid()) << "configuration " << i << ": " << why;
      EXPECT_GE(r.clearance, sc.problem.clearance);
    }
  }
}

TEST(ShippedScenarios, EachLoadsAndItsConfigurationsAreValid) {
  std::vector<std::string> names;
  for (const fs::path& file : yamlFiles(SCENARIO_DIR))
    names.push_back(file.filename().string());
  ASSERT_GE(names.size(), 5u);
  // The benchmark suite (defvol bench suite): every scene's start and goal valid too. It uses
  // only the project's own meshes, so it never depends on scenarios/ompl_app/.
  const auto suite = yamlFiles(std::string(SCENARIO_DIR) + "/suite");
  EXPECT_GE(suite.size(), 8u);
  for (const fs::path& file : suite)
    names.push_back("suite/" + file.filename().string());
  expectEachLoadsAndIsValid(names);
}

/// OMPL.app's meshes are not shipped (tools/copy_ompl_app_meshes.sh copies them from a local
/// checkout of OMPL.app): are they here?
bool omplAppMeshesPresent(std::initializer_list<const char*> files = {"Home_env.dae",
                                                                      "Abstract_env.dae"}) {
  for (const char* f : files)
    if (!fs::is_regular_file(fs::path(ASSET_DIR) / "ompl_app" / f))
      return false;
  return true;
}

constexpr const char* kOmplAppSkip =
    "OMPL.app's meshes are not in assets/ompl_app/ (they may not be redistributed, so they are "
    "not shipped); copy them with tools/copy_ompl_app_meshes.sh OMPLAPP_DIR to run this test";

/// The scenario files of a folder of scenarios/, named as loadShipped() takes them.
std::vector<std::string> shippedIn(const std::string& folder) {
  std::vector<std::string> names;
  for (const fs::path& file : yamlFiles(std::string(SCENARIO_DIR) + "/" + folder))
    names.push_back(folder + "/" + file.filename().string());
  return names;
}

TEST(OmplAppScenarios, EachLoadsAndItsConfigurationsAreValid) {
  if (!omplAppMeshesPresent({"Home_env.dae", "Abstract_env.dae", "spirelli_env.dae"}))
    GTEST_SKIP() << kOmplAppSkip;
  const std::vector<std::string> names = shippedIn("ompl_app");
  EXPECT_EQ(names.size(), 7u);
  expectEachLoadsAndIsValid(names);
}

// The independent check of generality: OMPL.app's worlds that the suite leaves alone.
TEST(OmplAppScenarios, TheIndependentChecksLoadAndTheirEndsAreValid) {
  if (!omplAppMeshesPresent(
          {"Twistycool_env.dae", "bugtrap_env.dae", "cubicles_env.dae", "Apartment_env.dae"}))
    GTEST_SKIP() << kOmplAppSkip;
  const std::vector<std::string> names = shippedIn("ompl_app_check");
  EXPECT_EQ(names.size(), 4u);
  expectEachLoadsAndIsValid(names);
}

TEST(OmplAppScenarios, WithoutTheMeshTheLoaderPointsAtTheCopyScript) {
  const fs::path dir =
      fs::temp_directory_path() / ("defvol_ompl_app_" + std::to_string(::getpid()));
  fs::create_directories(dir / "a" / "scenes");
  const fs::path file = dir / "a" / "scenes" / "home.yaml";
  {
    std::ifstream in(std::string(SCENARIO_DIR) + "/ompl_app/home_door.yaml");
    std::ofstream out(file);
    out << in.rdbuf();  // its mesh, ../../assets/ompl_app/Home_env.dae: dir/assets/, absent
  }
  const Result<Scenario> r = loadScenario(file.string());
  fs::remove_all(dir);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message.find("not found"), std::string::npos) << r.error().message;
  EXPECT_NE(r.error().message.find("tools/copy_ompl_app_meshes.sh"), std::string::npos)
      << r.error().message;
  // Other missing meshes get no such hint (the broken-file corpus has one: mesh_missing.yaml).
  const Result<Scenario> other =
      loadScenario(std::string(TEST_DATA_DIR) + "/bad_scenarios/mesh_missing.yaml");
  ASSERT_FALSE(other.ok());
  EXPECT_EQ(other.error().message.find("copy_ompl_app"), std::string::npos);
}

/// The shapes along the straight line from a to b in constraint space, 40 steps warm-started
/// from the Hermite guess at a (as a local planner would go), at the start's pose: how many
/// collide, and whether every one converged within the limits.
struct LineCheck {
  int colliding = 0;
  bool all_valid = true;
};

LineCheck checkLine(const Loaded& l, const PipeConstraint& a, const PipeConstraint& b) {
  const Scenario& sc = l.scenario;
  CollisionWorld world;
  addObstacles(sc, world);
  world.setBody(l.lattice.cells(), l.lattice.rest());
  ShapeSolver solver(l.lattice, SolverSettings{});
  Positions shape = hermiteGuess(l.lattice, a);
  LineCheck out;
  for (int s = 0; s <= 40; ++s) {
    const double t = s / 40.0;
    const PipeConstraint c{a.x + t * (b.x - a.x), a.y + t * (b.y - a.y), a.z + t * (b.z - a.z),
                           a.theta + t * (b.theta - a.theta), a.phi + t * (b.phi - a.phi)};
    const SolveResult r = solver.solve(c.fixedMasses(l.lattice), shape);
    shape = r.positions;
    out.all_valid =
        out.all_valid && r.converged() && checkShape(l.lattice, shape).valid(sc.problem.limits);
    out.colliding += world.at(shape, sc.problem.start.pose).inCollision(sc.problem.clearance);
  }
  return out;
}

bool straightLineCollides(const std::string& name) {
  const Loaded l = loadShipped(name);
  return checkLine(l, l.scenario.problem.start.constraint, l.scenario.problem.goal.constraint)
             .colliding > 0;
}

// cable_clips' comment: from the goal, face B raised straight up drifts the cable into clip 1's
// wall; raised 0.2 m while moved 0.04 m along x and -0.04 m along y, it comes out of both clips.
TEST(SuiteScenes, CableClipsGoalLiftsOutOfBothClipsOnlyWithADrift) {
  const Loaded l = loadShipped("suite/cable_clips.yaml");
  const PipeConstraint goal = l.scenario.problem.goal.constraint;
  PipeConstraint up = goal, lifted = goal;
  up.z += 0.2;
  lifted.x += 0.04;
  lifted.y -= 0.04;
  lifted.z += 0.2;
  EXPECT_GT(checkLine(l, goal, up).colliding, 0);
  const LineCheck out = checkLine(l, goal, lifted);
  EXPECT_EQ(out.colliding, 0);
  EXPECT_TRUE(out.all_valid);
}

TEST(ShippedScenarios, StraightLineMotionCollidesSoPlanningIsNeeded) {
  EXPECT_TRUE(straightLineCollides("cable_frame.yaml"));
  EXPECT_TRUE(straightLineCollides("small_post.yaml"));
  // The suite's anchored scenes say so in their comments.
  EXPECT_TRUE(straightLineCollides("suite/cable_clips.yaml"));
  EXPECT_TRUE(straightLineCollides("suite/grommet_plate.yaml"));
}

TEST(OmplAppScenarios, HomeCablesStraightLineMotionCollides) {
  if (!omplAppMeshesPresent())
    GTEST_SKIP() << kOmplAppSkip;
  EXPECT_TRUE(straightLineCollides("ompl_app/home_cable.yaml"));
}

TEST(ShippedScenarios, TheLHoleIsTheOnlyWayAndTooTightForTheRigidPipe) {
  const Loaded l = loadShipped("l_hole.yaml");
  const Scenario& sc = l.scenario;
  // The corner bound of the file's comments, from the scenario's own numbers.
  const double w = 0.22, t = sc.problem.object.spacing[1] * (sc.problem.object.dims[1] - 1);
  const double planar = 2.0 * (std::sqrt(2.0) * w - t);
  const double bound = std::hypot(planar, w - t);
  EXPECT_GT(l.lattice.length(), bound * 1.04);  // 0.60 against 0.571: 5 % too long
  // Face A may not go far enough from the centre for the pipe to reach round the plate's edge.
  const double reach = std::max({std::abs(sc.problem.bounds.position_min.x()),
                                 std::abs(sc.problem.bounds.position_max.x()),
                                 std::abs(sc.problem.bounds.position_min.y()),
                                 std::abs(sc.problem.bounds.position_max.y())}) +
                       l.lattice.length();
  EXPECT_LT(reach, 1.3 - 0.05);

  // ... but bent it fits the corner: the configuration of the file's comments is valid, with
  // room to spare beyond the margin.
  Configuration corner;
  corner.constraint = {0.359, 0.0, 0.359, 0.0, kPi / 2};
  corner.pose.linear() = Eigen::AngleAxisd(kPi / 2, Eigen::Vector3d::UnitY()).toRotationMatrix();
  corner.pose.translation() << -0.075, 0.0, 0.284;
  CollisionWorld world;
  addObstacles(sc, world);
  world.setBody(l.lattice.cells(), l.lattice.rest());
  ShapeSolver solver(l.lattice, SolverSettings{});
  const ConfigurationReport r = checkConfiguration(
      solver, corner.constraint.fixedMasses(l.lattice), hermiteGuess(l.lattice, corner.constraint),
      corner.pose, &world, sc.problem.limits, sc.problem.clearance, 1.0);
  std::string why;
  for (const auto& p : r.verdict.reasons)
    why += p + "; ";
  EXPECT_TRUE(r.valid()) << why;
  EXPECT_GT(r.clearance, 2.0 * sc.problem.clearance);
}

TEST(ShippedScenarios, TheJoggleWallsCornersAreTooTightForTheRigidPipeButBentItFits) {
  const Loaded l = loadShipped("suite/joggle_wall.yaml");
  const Scenario& sc = l.scenario;
  const double w = 0.22, t = sc.problem.object.spacing[1] * (sc.problem.object.dims[1] - 1);
  EXPECT_GT(l.lattice.length(), std::hypot(2.0 * (std::sqrt(2.0) * w - t), w - t) * 1.04);
  // Face A's bounds keep the pipe from reaching round the wall's edges (1.3 from the centre).
  for (int a : {0, 2}) {
    EXPECT_LT(std::max(std::abs(sc.problem.bounds.position_min[a]),
                       std::abs(sc.problem.bounds.position_max[a])) +
                  l.lattice.length(),
              1.3 - 0.05);
  }
  // l_hole's corner configuration, carried to each of the two corners: there the pipe comes down
  // -z and leaves along +x round the corner at the origin; here it comes along +y and leaves
  // along +x round (-0.4, 0, 0), then comes along +x and leaves along +y round (0.4, 0, 0).
  Eigen::Isometry3d l_hole_corner = Eigen::Isometry3d::Identity();
  l_hole_corner.linear() = Eigen::AngleAxisd(kPi / 2, Eigen::Vector3d::UnitY()).toRotationMatrix();
  l_hole_corner.translation() << -0.075, 0.0, 0.284;
  Eigen::Matrix3d first, second;
  first << 1, 0, 0, 0, 0, -1, 0, 1, 0;    // (x, y, z) -> (x, -z, y): -z to +y, x to x
  second << 0, 0, -1, 1, 0, 0, 0, -1, 0;  // (x, y, z) -> (-z, x, -y): -z to +x, x to +y
  CollisionWorld world;
  addObstacles(sc, world);
  world.setBody(l.lattice.cells(), l.lattice.rest());
  ShapeSolver solver(l.lattice, SolverSettings{});
  const PipeConstraint bent{0.359, 0.0, 0.359, 0.0, kPi / 2};
  for (const auto& [turn, centre] : {std::pair{first, Eigen::Vector3d(-0.4, 0, 0)},
                                     std::pair{second, Eigen::Vector3d(0.4, 0, 0)}}) {
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    pose.linear() = turn * l_hole_corner.linear();
    pose.translation() = centre + turn * l_hole_corner.translation();
    const ConfigurationReport r =
        checkConfiguration(solver, bent.fixedMasses(l.lattice), hermiteGuess(l.lattice, bent), pose,
                           &world, sc.problem.limits, sc.problem.clearance, 1.0);
    std::string why;
    for (const auto& p : r.verdict.reasons)
      why += p + "; ";
    EXPECT_TRUE(r.valid()) << "corner at x = " << centre.x() << ": " << why;
    EXPECT_GT(r.clearance, 2.0 * sc.problem.clearance);
  }
}

TEST(ShippedScenarios, TheEndOnHolePassesTheStraightPipeEndOn) {
  const Loaded l = loadShipped("suite/end_on_hole.yaml");
  const Scenario& sc = l.scenario;
  // Face A's bounds keep the pipe from reaching round the wall's edges (1.2 from the hole).
  for (int a : {1, 2}) {
    EXPECT_LT(std::max(std::abs(sc.problem.bounds.position_min[a]),
                       std::abs(sc.problem.bounds.position_max[a])) +
                  l.lattice.length() + 0.035,
              1.2);
  }
  // Straight and end-on, centred in the hole: valid, with room to spare.
  CollisionWorld world;
  addObstacles(sc, world);
  world.setBody(l.lattice.cells(), l.lattice.rest());
  ShapeSolver solver(l.lattice, SolverSettings{});
  const PipeConstraint rest = PipeConstraint::rest(l.lattice);
  Eigen::Isometry3d through = Eigen::Isometry3d::Identity();
  through.translation() << -0.4, 0.0, 0.0;
  const ConfigurationReport r =
      checkConfiguration(solver, rest.fixedMasses(l.lattice), hermiteGuess(l.lattice, rest),
                         through, &world, sc.problem.limits, sc.problem.clearance, 1.0);
  EXPECT_TRUE(r.valid());
  EXPECT_GT(r.clearance, 0.04);  // (0.14 - 0.05) / 2 = 0.045 on every side
}

// ---- the suite's key passage configurations ---------------------------------------------------

/// The report on one configuration of a shipped scenario (the shape minimized from the Hermite
/// guess), against all its obstacles, or only those named in `only`.
ConfigurationReport checkAt(const Loaded& l, const PipeConstraint& c, const Eigen::Isometry3d& pose,
                            const std::vector<std::string>& only = {}) {
  Scenario sc = l.scenario;
  if (!only.empty()) {
    std::vector<Obstacle> kept;
    for (const Obstacle& o : sc.obstacles)
      if (std::find(only.begin(), only.end(), o.name) != only.end())
        kept.push_back(o);
    sc.obstacles = kept;
  }
  CollisionWorld world;
  addObstacles(sc, world);
  world.setBody(l.lattice.cells(), l.lattice.rest());
  ShapeSolver solver(l.lattice, SolverSettings{});
  return checkConfiguration(solver, c.fixedMasses(l.lattice), hermiteGuess(l.lattice, c), pose,
                            &world, sc.problem.limits, sc.problem.clearance, 1.0);
}

std::string problems(const ConfigurationReport& r) {
  std::string why;
  for (const auto& p : r.verdict.reasons)
    why += p + "; ";
  return why;
}

Eigen::Isometry3d placed(const Eigen::Vector3d& position, double yaw_deg) {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.linear() =
      Eigen::AngleAxisd(yaw_deg * kPi / 180, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  pose.translation() = position;
  return pose;
}

TEST(SuiteScenes, TheCrankedDuctsCornersAreTooTightForTheRigidPipeButBentItFits) {
  const Loaded l = loadShipped("suite/cranked_duct.yaml");
  const Scenario& sc = l.scenario;
  const double w = 0.22, t = sc.problem.object.spacing[1] * (sc.problem.object.dims[1] - 1);
  EXPECT_GT(l.lattice.length(), std::hypot(2.0 * (std::sqrt(2.0) * w - t), w - t) * 1.04);
  // l_hole's corner configuration turned to each bend: in along +y and up +z round the origin,
  // then up +z and out along +x round (0, 0, 0.8) (the file's comments give both poses).
  const PipeConstraint bent{0.359, 0.0, 0.359, 0.0, kPi / 2};
  Eigen::Isometry3d second = Eigen::Isometry3d::Identity();
  second.linear() = Eigen::Quaterniond(0, std::sqrt(0.5), 0, std::sqrt(0.5)).toRotationMatrix();
  second.translation() << -0.075, 0.0, 0.516;
  for (const Eigen::Isometry3d& pose : {placed({0.0, -0.284, -0.075}, 90), second}) {
    const ConfigurationReport r = checkAt(l, bent, pose);
    EXPECT_TRUE(r.valid()) << "corner with face A at " << pose.translation().transpose() << ": "
                           << problems(r);
    EXPECT_GT(r.clearance, 2.0 * sc.problem.clearance);
  }
  // The straight pipe across the first bend at 45 degrees (along +y and +z), centred on the
  // corner, collides: it does not simply turn there.
  Eigen::Isometry3d diagonal = Eigen::Isometry3d::Identity();
  diagonal.linear() = Eigen::AngleAxisd(kPi / 4, Eigen::Vector3d::UnitX()).toRotationMatrix() *
                      Eigen::AngleAxisd(kPi / 2, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  diagonal.translation() = -0.3 * (diagonal.linear() * Eigen::Vector3d::UnitX());
  EXPECT_NEAR((diagonal.linear() * Eigen::Vector3d::UnitX()).y(), std::sqrt(0.5), 1e-9);
  EXPECT_FALSE(checkAt(l, PipeConstraint::rest(l.lattice), diagonal).valid());
}

TEST(SuiteScenes, TheApartmentsDoorwaysAndHallPassTheStraightPipe) {
  const Loaded l = loadShipped("suite/apartment_doors.yaml");
  const PipeConstraint rest = PipeConstraint::rest(l.lattice);
  for (const Eigen::Isometry3d& pose : {placed({-1.0, 0.55, 0.45}, 0), placed({0.0, -0.5, 0.6}, 90),
                                        placed({0.0, -0.55, 0.45}, 0)}) {
    const ConfigurationReport r = checkAt(l, rest, pose);
    EXPECT_TRUE(r.valid()) << "face A at " << pose.translation().transpose() << ": " << problems(r);
    EXPECT_GT(r.clearance, 0.2);  // (0.5 - 0.05) / 2 = 0.225 in a doorway
  }
  // Level along x the pipe does not fit in the 0.9 m hall, nor standing up in a doorway (0.9 m).
  EXPECT_FALSE(checkAt(l, rest, placed({-0.5, 0.0, 0.6}, 0)).valid());
  Eigen::Isometry3d standing = Eigen::Isometry3d::Identity();
  standing.linear() = Eigen::AngleAxisd(-kPi / 2, Eigen::Vector3d::UnitY()).toRotationMatrix();
  standing.translation() << -0.5, 0.55, 0.05;
  EXPECT_FALSE(checkAt(l, rest, standing).valid());
}

TEST(SuiteScenes, TheRackIsThreadedEndOnThroughItsFrames) {
  const Loaded l = loadShipped("suite/rack_thread.yaml");
  const PipeConstraint rest = PipeConstraint::rest(l.lattice);
  // Half threaded (through the frames at x = 0.2 and 0.6) and lined up east of the rack.
  for (const Eigen::Isometry3d& pose : {placed({0.0, 0.0, 0.6}, 0), placed({0.7, 0.0, 0.6}, 0)}) {
    const ConfigurationReport r = checkAt(l, rest, pose);
    EXPECT_TRUE(r.valid()) << "face A at " << pose.translation().transpose() << ": " << problems(r);
    EXPECT_GT(r.clearance, 0.1);  // (0.34 - 0.05) / 2 = 0.145 in a window
  }
  // On the straight translation from the start (in front) to the goal (threaded), in the plane
  // of the front posts: collides.
  EXPECT_FALSE(checkAt(l, rest, placed({-0.75, -0.3, 0.6}, 0)).valid());
  // Tilted 15 degrees in the vertical plane (over the 12.9 of the comments), centred in the rack.
  Eigen::Isometry3d tilted = Eigen::Isometry3d::Identity();
  tilted.linear() = Eigen::AngleAxisd(-15 * kPi / 180, Eigen::Vector3d::UnitY()).toRotationMatrix();
  tilted.translation() =
      Eigen::Vector3d(0, 0, 0.6) - 0.75 * (tilted.linear() * Eigen::Vector3d::UnitX());
  EXPECT_FALSE(checkAt(l, rest, tilted).valid());
}

TEST(SuiteScenes, TheGrommetPlatesGoalPassesItsHole) {
  const Loaded l = loadShipped("suite/grommet_plate.yaml");
  const Scenario& sc = l.scenario;
  // Against the plate alone (the base is 0.01 behind face A): 0.03 on each side in the hole.
  const ConfigurationReport r =
      checkAt(l, sc.problem.goal.constraint, sc.problem.goal.pose, {"plate"});
  EXPECT_TRUE(r.valid()) << problems(r);
  EXPECT_GT(r.clearance, 0.02);
  // The start is on the anchor's side of the plate, clear of it.
  EXPECT_TRUE(checkAt(l, sc.problem.start.constraint, sc.problem.start.pose, {"plate"}).valid());
  // On the way in: the end pushed s through the hole (centre c, axis at yaw a0), face B turned
  // from the hole's axis towards the goal's 60 degrees in proportion; valid, with room.
  const Eigen::Vector2d c(0.9062, 0.4457);
  const double a0 = 52.77, s_goal = 0.15;
  for (double s : {0.02, 0.05, 0.08, 0.11}) {
    const double tb = a0 + s / s_goal * (60.0 - a0), m = (a0 + tb) / 2 * kPi / 180;
    const PipeConstraint in{c.x() + s * std::cos(m), c.y() + s * std::sin(m), 0.0, tb * kPi / 180,
                            0.0};
    const ConfigurationReport w = checkAt(l, in, sc.problem.goal.pose, {"plate"});
    EXPECT_TRUE(w.valid()) << "pushed " << s << " through: " << problems(w);
    EXPECT_GT(w.clearance, 0.02) << "pushed " << s << " through";
  }
}

TEST(SuiteScenes, TheFlatSlotPassesTheStripOnlyRolledFlat) {
  const Loaded l = loadShipped("suite/flat_slot.yaml");
  const PipeConstraint rest = PipeConstraint::rest(l.lattice);
  // Straight, flat and end-on, centred in the slot: 0.05 beside it and 0.02 above and below.
  const ConfigurationReport r = checkAt(l, rest, placed({-0.4, 0.0, 0.0}, 0));
  EXPECT_TRUE(r.valid()) << problems(r);
  EXPECT_GT(r.clearance, 0.015);
  // Rolled 15 degrees about its axis (over the 11.7 of the comments): collides.
  Eigen::Isometry3d rolled = placed({-0.4, 0.0, 0.0}, 0);
  rolled.linear() = Eigen::AngleAxisd(15 * kPi / 180, Eigen::Vector3d::UnitX()).toRotationMatrix();
  EXPECT_FALSE(checkAt(l, rest, rolled).valid());
  // Face A's bounds keep the strip from reaching round the wall's edges (1.2 from the slot).
  const Scenario& sc = l.scenario;
  for (int a : {1, 2}) {
    EXPECT_LT(std::max(std::abs(sc.problem.bounds.position_min[a]),
                       std::abs(sc.problem.bounds.position_max[a])) +
                  std::hypot(l.lattice.length(), 0.1, 0.015),
              1.2 - 0.05);
  }
}

// ---- the project's meshes ---------------------------------------------------------------------

// ---- scenes where only a bent shape passes (scenarios/bending/) --------------------------------

/// The shape of r placed at pose: #N positions in the world.
std::vector<Eigen::Vector3d> placedMasses(const ConfigurationReport& r,
                                          const Eigen::Isometry3d& pose) {
  std::vector<Eigen::Vector3d> out;
  for (Eigen::Index m = 0; m < r.solve.positions.rows(); ++m)
    out.push_back(pose * Eigen::Vector3d(r.solve.positions.row(m).transpose()));
  return out;
}

/// The centre line of r's shape placed at pose: per cross-section along the lattice, the mean of
/// its masses (#nx points in the world).
std::vector<Eigen::Vector3d> placedCentreLine(const Lattice& lattice, const ConfigurationReport& r,
                                              const Eigen::Isometry3d& pose) {
  std::vector<Eigen::Vector3d> centre(lattice.nx(), Eigen::Vector3d::Zero());
  for (int i = 0; i < lattice.nx(); ++i) {
    for (int j = 0; j < lattice.ny(); ++j)
      for (int k = 0; k < lattice.nz(); ++k)
        centre[i] += r.solve.positions.row(lattice.index(i, j, k)).transpose();
    centre[i] = pose * Eigen::Vector3d(centre[i] / (lattice.ny() * lattice.nz()));
  }
  return centre;
}

/// How many masses lie in the slab |y| <= half_thickness of a wall in the x–z plane; each is
/// expected inside its opening |x| < half_width, z_lo < z < z_hi.
int expectThroughOpening(const std::vector<Eigen::Vector3d>& masses, double half_thickness,
                         double half_width, double z_lo, double z_hi) {
  int in_slab = 0;
  for (const Eigen::Vector3d& p : masses) {
    if (std::abs(p.y()) > half_thickness)
      continue;
    ++in_slab;
    EXPECT_LT(std::abs(p.x()), half_width) << p.transpose();
    EXPECT_GT(p.z(), z_lo) << p.transpose();
    EXPECT_LT(p.z(), z_hi) << p.transpose();
  }
  return in_slab;
}

TEST(BendingScenarios, EachLoadsAndItsConfigurationsAreValid) {
  const std::vector<std::string> names = shippedIn("bending");
  EXPECT_GE(names.size(), 1u);
  expectEachLoadsAndIsValid(names);
}

// The header's two halves: no straight pole reaches through (the bound, from the building's
// own measures), and the U through the window is a valid configuration with room to spare.
TEST(BendingScenarios, ThePoleBetweenTheRoomsPassesOnlyBent) {
  const Loaded l = loadShipped("bending/pole_rooms.yaml");
  const double L = l.lattice.length(), t = 0.04, T = 0.3, w = 0.3, depth = 0.6;
  const double alpha = std::atan(std::sqrt(2.0) * (w - t) / T);
  EXPECT_GT(L * std::cos(alpha) - T, depth + 0.04);
  const PipeConstraint u{0.0, 0.5, 0.0, kPi, 0.0};
  const ConfigurationReport r = checkAt(l, u, placed({-0.573, -0.25, 0.4}, 0.0));
  EXPECT_TRUE(r.valid()) << problems(r);
  EXPECT_GT(r.clearance, 0.05);
  // Its turn is in the window: masses inside the partition's slab, all within its opening.
  const auto masses = placedMasses(r, placed({-0.573, -0.25, 0.4}, 0.0));
  EXPECT_GT(expectThroughOpening(masses, 0.15, 0.15, 0.25, 0.55), 5);
}

// The goal weaves: its centre line is in front of the rack (y < 0) at the outer posts and
// behind it at the middle one, clear of each by more than the cable's half width and the margin,
// where a straight line crosses the rack's plane once at most.
TEST(BendingScenarios, TheCableWeaveGoalCrossesTheRackTwice) {
  const Loaded l = loadShipped("bending/cable_weave.yaml");
  const Scenario& sc = l.scenario;
  ASSERT_TRUE(sc.problem.anchor.has_value());
  const ConfigurationReport r = checkAt(l, sc.problem.goal.constraint, *sc.problem.anchor);
  ASSERT_TRUE(r.valid()) << problems(r);
  EXPECT_GT(r.clearance, 0.02);
  const std::vector<Eigen::Vector3d> centre = placedCentreLine(l.lattice, r, *sc.problem.anchor);
  const int n = static_cast<int>(centre.size());
  // The centre line's y where it passes x (between the slices around it).
  const auto yAt = [&](double x) {
    for (int i = 0; i + 1 < n; ++i)
      if ((centre[i].x() - x) * (centre[i + 1].x() - x) <= 0.0) {
        const double f = (x - centre[i].x()) / (centre[i + 1].x() - centre[i].x());
        return centre[i].y() + f * (centre[i + 1].y() - centre[i].y());
      }
    ADD_FAILURE() << "the centre line does not pass x = " << x;
    return 0.0;
  };
  const double reach = 0.02 + 0.015 + sc.problem.clearance;  // post half width, cable half width
  EXPECT_LT(yAt(-0.33), -reach);
  EXPECT_GT(yAt(0.0), reach);
  EXPECT_LT(yAt(0.37), -reach);
}

// The goal lies wholly inside the duct's bounding box, whose diagonal is shorter than the hose:
// no straight hose fits there.
TEST(BendingScenarios, TheHoseUBendGoalIsInsideTheDuct) {
  const Loaded l = loadShipped("bending/hose_u_bend.yaml");
  const Scenario& sc = l.scenario;
  const Eigen::Vector3d lo(0.0, -0.08, 0.22), hi(0.75, 0.58, 0.38);
  EXPECT_LT((hi - lo).norm(), l.lattice.length());
  const ConfigurationReport r = checkAt(l, sc.problem.goal.constraint, sc.problem.goal.pose);
  ASSERT_TRUE(r.valid()) << problems(r);
  EXPECT_GT(r.clearance, 0.02);
  for (const Eigen::Vector3d& p : placedMasses(r, sc.problem.goal.pose))
    EXPECT_TRUE((p.array() > lo.array()).all() && (p.array() < hi.array()).all()) << p.transpose();
}

// The goal is on the coil's curved axis, which no straight rod as long fits along: the bound of
// the header from the coil's own measures.
TEST(BendingScenarios, TheRodCoilGoalFollowsTheCoilsAxis) {
  const Loaded l = loadShipped("bending/rod_coil.yaml");
  const Scenario& sc = l.scenario;
  const double R = 0.5, r = 0.07 - 0.012;
  EXPECT_LT(std::hypot(4.0 * std::sqrt(R * r), 2.0 * r), l.lattice.length());
  EXPECT_GT(130.0, 2.0 * std::acos((R - r) / (R + r)) * 180.0 / kPi);
  const ConfigurationReport r_goal = checkAt(l, sc.problem.goal.constraint, sc.problem.goal.pose);
  ASSERT_TRUE(r_goal.valid()) << problems(r_goal);
  EXPECT_GT(r_goal.clearance, 0.02);
  const std::vector<Eigen::Vector3d> centre =
      placedCentreLine(l.lattice, r_goal, sc.problem.goal.pose);
  for (size_t i = 0; i < centre.size(); ++i) {
    const Eigen::Vector3d& c = centre[i];
    EXPECT_NEAR(std::hypot(c.x(), c.y()), R, 2e-3) << "slice " << i;
    EXPECT_NEAR(c.z(), 0.3, 1e-6) << "slice " << i;
    const double angle = std::atan2(c.y(), c.x()) * 180.0 / kPi;
    EXPECT_GT(angle, 10.0) << "slice " << i;
    EXPECT_LT(angle, 120.0) << "slice " << i;
  }
}

// The curved coil is closed, and its core is free within 0.058 of its axis (less the polygonal
// wire's chords), with no turn nearer: the rod's curved tube.
// A flat 0.5 plate's cut by the wall is at least 0.5 long, more than the slot's diagonal; bent a
// quarter turn, its chord along the slot, it passes with room on every side.
TEST(BendingScenarios, ThePlateSlotPassesThePlateOnlyBent) {
  const Loaded l = loadShipped("bending/plate_slot.yaml");
  const Scenario& sc = l.scenario;
  EXPECT_LT(std::hypot(0.476, 0.125), 0.5);
  const PipeConstraint bent{0.3183, 0.0, 0.3183, 0.0, kPi / 2};
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.linear() = Eigen::AngleAxisd(kPi / 4, Eigen::Vector3d::UnitY()).toRotationMatrix();
  pose.translation() << -0.2251, 0.0, 0.4483;
  const ConfigurationReport r = checkAt(l, bent, pose);
  ASSERT_TRUE(r.valid()) << problems(r);
  EXPECT_GT(r.clearance, sc.problem.clearance);
  // Through the wall: masses on both sides of it, and those in its slab inside the slot.
  const auto masses = placedMasses(r, pose);
  const auto beyond = [&](double side) {
    return std::count_if(masses.begin(), masses.end(),
                         [&](const Eigen::Vector3d& p) { return side * p.y() > 0.025; });
  };
  EXPECT_GT(beyond(-1.0), 50);
  EXPECT_GT(beyond(1.0), 50);
  EXPECT_GT(expectThroughOpening(masses, 0.025, 0.238, 0.3375, 0.4625), 0);
}

// The goal goes over the wall, not round it: every mass above the wall's width is above its
// top, and the face B ends behind it.
TEST(BendingScenarios, TheCableOverTheWallGoesOverIt) {
  const Loaded l = loadShipped("bending/cable_over_wall.yaml");
  const Scenario& sc = l.scenario;
  ASSERT_TRUE(sc.problem.anchor.has_value());
  EXPECT_LT(l.lattice.length(), 2.0);  // round an end of the wall is 2 m along it from A
  const ConfigurationReport r = checkAt(l, sc.problem.goal.constraint, *sc.problem.anchor);
  ASSERT_TRUE(r.valid()) << problems(r);
  double lowest_over = 1e9, b_y = 0.0;
  for (const Eigen::Vector3d& p : placedMasses(r, *sc.problem.anchor)) {
    if (std::abs(p.y()) <= 0.15)
      lowest_over = std::min(lowest_over, p.z());
    b_y = std::max(b_y, p.y());
  }
  EXPECT_GT(lowest_over, 0.55 + 0.05);
  EXPECT_GT(b_y, 0.15 + 0.05);
}

TEST(Assets, TheCurvedCoilIsClosedAndItsCoreIsFree) {
  const Result<ImportedMesh> m = loadMesh(std::string(ASSET_DIR) + "/curved_coil.obj");
  ASSERT_TRUE(m.ok()) << m.error().message;
  EXPECT_TRUE(isClosed(m.value().mesh));
  EXPECT_EQ(m.value().mesh.F.rows(), 18180);
  CollisionWorld world;
  world.addMesh(m.value().mesh, Eigen::Isometry3d::Identity());
  for (double deg = 2.0; deg <= 128.0; deg += 2.0) {
    const double a = deg * kPi / 180.0;
    const Eigen::Vector3d axis(0.5 * std::cos(a), 0.5 * std::sin(a), 0.0);
    const double c = world.pointClearance(axis, 0.2);
    EXPECT_GT(c, 0.057) << deg << " degrees";
    EXPECT_LT(c, 0.059) << deg << " degrees";
  }
}

TEST(Assets, MeshesAreClosedAndHaveTheirDocumentedSize) {
  struct Expected {
    const char* file;
    Eigen::Vector3d min, max;
  };
  for (const Expected& e : {Expected{"l_hole_block.obj", {-1.3, -1.3, -0.4}, {1.3, 1.3, 0.45}},
                            Expected{"window_frame.stl", {0, 0, 0}, {1.0, 0.06, 0.9}},
                            Expected{"square_hole_wall.obj", {-0.05, -1.2, -1.2}, {0.05, 1.2, 1.2}},
                            Expected{"joggle_wall.obj", {-1.3, -0.4, -1.3}, {1.3, 0.4, 1.3}},
                            Expected{"clip.obj", {-0.02, -0.1, -0.1}, {0.02, 0.1, 0.1}},
                            Expected{"u_clip.obj", {-0.02, -0.07, -0.07}, {0.02, 0.07, 0.05}},
                            Expected{"apartment.obj", {-2.1, -1.1, -0.1}, {2.1, 1.1, 1.3}},
                            Expected{"cranked_duct.obj", {-0.5, -0.9, -0.5}, {1.2, 0.5, 1.2}},
                            Expected{"rack.obj", {-0.63, -0.33, 0}, {0.63, 0.33, 1.23}},
                            Expected{"grommet_plate.obj", {-0.02, -0.8, -0.8}, {0.02, 0.8, 0.8}},
                            Expected{"slot_wall.obj", {-0.05, -1.2, -1.2}, {0.05, 1.2, 1.2}},
                            Expected{"two_rooms.obj", {-1.25, -0.8, -0.05}, {1.25, 0.8, 0.85}},
                            Expected{"weave_rack.obj", {-0.6, -0.02, 0}, {0.6, 0.02, 0.84}},
                            Expected{"u_bend_duct.obj", {0, -0.3, 0.1}, {0.9, 0.8, 0.5}},
                            Expected{"narrow_slot_wall.obj", {-2, -0.025, 0}, {2, 0.025, 2}},
                            Expected{"low_wall.obj", {-2, -0.15, 0}, {2, 0.15, 0.55}}}) {
    SCOPED_TRACE(e.file);
    const Result<ImportedMesh> m = loadMesh(std::string(ASSET_DIR) + "/" + e.file);
    ASSERT_TRUE(m.ok()) << m.error().message;
    const TriangleMesh& mesh = m.value().mesh;
    EXPECT_TRUE(isClosed(mesh));
    // assimp keeps vertices in single precision: 1e-6 m is a few float ulps at 1 m.
    EXPECT_LT((mesh.V.colwise().minCoeff().transpose() - e.min).norm(), 1e-6);
    EXPECT_LT((mesh.V.colwise().maxCoeff().transpose() - e.max).norm(), 1e-6);
  }
}

// OMPL.app's worlds state Z_UP, yet their height runs along the file's -y: they were modelled
// for assimp's Z_UP -> Y_UP turn, (x, y, z) -> (x, z, -y), whose output OMPL.app reads as z up.
// The suite's scenarios therefore give them rpy [-90, 0, 0]; this pins down why.
TEST(Assets, OmplAppHomeStandsOnItsFloorOnlyAfterAssimpsTurn) {
  if (!omplAppMeshesPresent())
    GTEST_SKIP() << kOmplAppSkip;
  const Result<ImportedMesh> m = loadMesh(std::string(ASSET_DIR) + "/ompl_app/Home_env.dae");
  ASSERT_TRUE(m.ok()) << m.error().message;
  EXPECT_EQ(m.value().frame.up, UpAxis::kZ);
  const Eigen::MatrixX3d& V = m.value().mesh.V;
  // As the file states it: 142 units deep along -y, flat in z.
  EXPECT_NEAR(V.col(1).minCoeff(), -142.33, 0.01);
  EXPECT_NEAR(V.col(1).maxCoeff(), 0.197, 0.01);
  EXPECT_GT(V.col(2).maxCoeff() - V.col(2).minCoeff(), 700.0);
  // rpy [-90, 0, 0] maps y to -z: floor at z = -0.2, walls up to 142, as in OMPL.app's Home.cfg.
  const Eigen::VectorXd z = -V.col(1);
  EXPECT_NEAR(z.minCoeff(), -0.197, 0.01);
  EXPECT_NEAR(z.maxCoeff(), 142.33, 0.01);
}

TEST(Assets, TheTunnelIsOpenAndTheCubeSolid) {
  const TriangleMesh block = loadMesh(std::string(ASSET_DIR) + "/l_hole_block.obj").value().mesh;
  LatticeSettings s;
  s.dims = {2, 2, 2};
  s.spacing = {0.02, 0.02, 0.02};
  s.material = materialFromYoungPoisson(1e6, 0.3).value();
  const Lattice probe = Lattice::create(s).value();
  CollisionWorld world;
  world.addMesh(block, Eigen::Isometry3d::Identity());
  world.setBody(probe.cells(), probe.rest());
  const auto place = [&](double x, double y, double z) {
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    T.translation() << x - 0.01, y, z;  // the probe's cell spans x ∈ [0, 0.02] from face A
    return world.at(probe.rest(), T);
  };
  // In the vertical leg and in the horizontal leg: 0.11 from the walls, less the probe's
  // half-size.
  EXPECT_NEAR(place(0, 0, 0.25).clearance(1.0), 0.10, 1e-6);
  EXPECT_NEAR(place(0.25, 0, 0).clearance(1.0), 0.10, 1e-6);
  // Inside the cube's solid part, and above the plate.
  EXPECT_TRUE(place(0, 0.25, -0.25).inCollision());
  EXPECT_NEAR(place(0.6, 0.6, 0.6).clearance(1.0), 0.6 - 0.45 - 0.01, 1e-6);
}

}  // namespace
}  // namespace defvol
