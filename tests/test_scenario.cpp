// Scenario files: the broken-file corpus and its messages, what the loader makes of a valid
// file (units, rotations, relative paths, defaults), the shipped scenarios (their start and goal
// are valid, their straight-line motions collide), and the project's meshes.

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "app/scenario_loader.h"
#include "app/scenario_world.h"
#include "sim/configuration_check.h"
#include "sim/initial_guess.h"
#include "sim/mesh_import.h"

namespace defvol::app {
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
  const auto files = yamlFiles(fs::path(TEST_DATA_DIR) / "bad_scenarios");
  ASSERT_GE(files.size(), 25u);
  for (const fs::path& file : files) {
    std::ifstream in(file);
    std::string header;
    std::getline(in, header);
    const std::string tag = "# expect: ";
    ASSERT_EQ(header.rfind(tag, 0), 0u) << file;
    const std::string expect = header.substr(tag.size());
    const size_t split = expect.find(": ");
    ASSERT_NE(split, std::string::npos) << file;
    const std::string location = file.string() + ":" + expect.substr(0, split) + ": ";
    const std::string text = expect.substr(split + 2);

    const Result<Scenario> r = loadScenario(file.string());
    ASSERT_FALSE(r.ok()) << file;
    const std::string& msg = r.error().message;
    EXPECT_EQ(msg.rfind(location, 0), 0u)
        << file << "\n  got: " << msg << "\n  want at " << location;
    EXPECT_NE(msg.find(text), std::string::npos) << file << "\n  got: " << msg;
    EXPECT_EQ(msg.find('\n'), std::string::npos) << "one line: " << msg;
  }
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
  EXPECT_EQ(sc.object.dims, (std::array<int, 3>{6, 3, 3}));
  EXPECT_DOUBLE_EQ(sc.object.material.lambda, 1.0e6);
  EXPECT_DOUBLE_EQ(sc.object.zeta, 0.5);
  EXPECT_DOUBLE_EQ(sc.limits.strain, ShapeLimits{}.strain);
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
  EXPECT_TRUE((sc.start.pose.linear() * Eigen::Vector3d::UnitX())
                  .isApprox(-Eigen::Vector3d::UnitZ(), 1e-12));
  EXPECT_DOUBLE_EQ(sc.start.constraint.x, 0.25);  // rest: (nx − 1) lx
  EXPECT_NEAR(sc.goal.constraint.theta, 30 * kPi / 180, 1e-15);
  EXPECT_NEAR(sc.goal.constraint.phi, -10 * kPi / 180, 1e-15);
  EXPECT_DOUBLE_EQ(sc.goal.constraint.z, 0.0);
  EXPECT_NEAR(sc.bounds.constraint_max[3], kPi / 2, 1e-15);
  EXPECT_EQ(sc.bounds.position_min, Eigen::Vector3d(-1, -1, -1));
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
  EXPECT_TRUE(sc.start.pose.isApprox(*sc.anchor));
  EXPECT_TRUE(sc.goal.pose.isApprox(*sc.anchor));
  EXPECT_TRUE(sc.anchor->translation().isApprox(Eigen::Vector3d(0.1, 0.2, 0.3)));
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
  const Lattice lattice = Lattice::create(sc.object).value();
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
  Lattice lattice = Lattice::create(r.value().object).value();
  return {std::move(r).value(), std::move(lattice)};
}

TEST(ShippedScenarios, EachLoadsAndItsConfigurationsAreValid) {
  const auto files = yamlFiles(SCENARIO_DIR);
  ASSERT_GE(files.size(), 5u);
  for (const fs::path& file : files) {
    SCOPED_TRACE(file.string());
    const Loaded l = loadShipped(file.filename().string());
    const Scenario& sc = l.scenario;
    CollisionWorld world;
    addObstacles(sc, world);
    world.setLattice(l.lattice);
    ShapeSolver solver(l.lattice, SolverSettings{});
    std::vector<std::pair<FixedMasses, Positions>> cases;
    std::vector<Eigen::Isometry3d> poses;
    if (sc.kind == Scenario::Kind::kPlan) {
      for (const Configuration* c : {&sc.start, &sc.goal}) {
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
      const ConfigurationReport r = checkConfiguration(
          solver, cases[i].first, cases[i].second, poses[i], &world, sc.limits, sc.clearance, 1.0);
      std::string why;
      for (const auto& p : r.problems)
        why += p + "; ";
      EXPECT_TRUE(r.valid) << "configuration " << i << ": " << why;
      EXPECT_GE(r.clearance, sc.clearance);
    }
  }
}

/// Along the straight line from start to goal in constraint space (warm-started, as a local
/// planner would), is some shape in collision?
bool straightLineCollides(const std::string& name) {
  const Loaded l = loadShipped(name);
  const Scenario& sc = l.scenario;
  CollisionWorld world;
  addObstacles(sc, world);
  world.setLattice(l.lattice);
  ShapeSolver solver(l.lattice, SolverSettings{});
  const PipeConstraint& a = sc.start.constraint;
  const PipeConstraint& b = sc.goal.constraint;
  Positions shape = hermiteGuess(l.lattice, a);
  bool collides = false;
  for (int s = 0; s <= 40; ++s) {
    const double t = s / 40.0;
    const PipeConstraint c{a.x + t * (b.x - a.x), a.y + t * (b.y - a.y), a.z + t * (b.z - a.z),
                           a.theta + t * (b.theta - a.theta), a.phi + t * (b.phi - a.phi)};
    const SolveResult r = solver.solve(c.fixedMasses(l.lattice), shape);
    shape = r.positions;
    world.updateLattice(shape, sc.start.pose);
    collides = collides || world.inCollision(sc.clearance);
  }
  return collides;
}

TEST(ShippedScenarios, StraightLineMotionCollidesSoPlanningIsNeeded) {
  EXPECT_TRUE(straightLineCollides("cable_frame.yaml"));
  EXPECT_TRUE(straightLineCollides("small_post.yaml"));
}

TEST(ShippedScenarios, TheLHoleIsTheOnlyWayAndTooTightForTheRigidPipe) {
  const Loaded l = loadShipped("l_hole.yaml");
  const Scenario& sc = l.scenario;
  // The corner bound of the file's comments, from the scenario's own numbers.
  const double w = 0.22, t = sc.object.spacing[1] * (sc.object.dims[1] - 1);
  const double planar = 2.0 * (std::sqrt(2.0) * w - t);
  const double bound = std::hypot(planar, w - t);
  EXPECT_GT(l.lattice.length(), bound * 1.04);  // 0.60 against 0.571: 5 % too long
  // Face A may not go far enough from the centre for the pipe to reach round the plate's edge.
  const double reach =
      std::max({std::abs(sc.bounds.position_min.x()), std::abs(sc.bounds.position_max.x()),
                std::abs(sc.bounds.position_min.y()), std::abs(sc.bounds.position_max.y())}) +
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
  world.setLattice(l.lattice);
  ShapeSolver solver(l.lattice, SolverSettings{});
  const ConfigurationReport r = checkConfiguration(
      solver, corner.constraint.fixedMasses(l.lattice), hermiteGuess(l.lattice, corner.constraint),
      corner.pose, &world, sc.limits, sc.clearance, 1.0);
  std::string why;
  for (const auto& p : r.problems)
    why += p + "; ";
  EXPECT_TRUE(r.valid) << why;
  EXPECT_GT(r.clearance, 2.0 * sc.clearance);
}

// ---- the project's meshes ---------------------------------------------------------------------

TEST(Assets, MeshesAreClosedAndHaveTheirDocumentedSize) {
  struct Expected {
    const char* file;
    Eigen::Vector3d min, max;
  };
  for (const Expected& e : {Expected{"l_hole_block.obj", {-1.3, -1.3, -0.4}, {1.3, 1.3, 0.45}},
                            Expected{"window_frame.stl", {0, 0, 0}, {1.0, 0.06, 0.9}}}) {
    SCOPED_TRACE(e.file);
    const Result<TriangleMesh> m = loadMesh(std::string(ASSET_DIR) + "/" + e.file);
    ASSERT_TRUE(m.ok()) << m.error().message;
    EXPECT_TRUE(isClosed(m.value()));
    // assimp keeps vertices in single precision: 1e-6 m is a few float ulps at 1 m.
    EXPECT_LT((m.value().V.colwise().minCoeff().transpose() - e.min).norm(), 1e-6);
    EXPECT_LT((m.value().V.colwise().maxCoeff().transpose() - e.max).norm(), 1e-6);
  }
}

TEST(Assets, TheTunnelIsOpenAndTheCubeSolid) {
  const TriangleMesh block = loadMesh(std::string(ASSET_DIR) + "/l_hole_block.obj").value();
  LatticeSettings s;
  s.dims = {2, 2, 2};
  s.spacing = {0.02, 0.02, 0.02};
  s.material = materialFromYoungPoisson(1e6, 0.3).value();
  const Lattice probe = Lattice::create(s).value();
  CollisionWorld world;
  world.addMesh(block, Eigen::Isometry3d::Identity());
  world.setLattice(probe);
  const auto place = [&](double x, double y, double z) {
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    T.translation() << x - 0.01, y, z;  // the probe's cell spans x ∈ [0, 0.02] from face A
    world.updateLattice(probe.rest(), T);
  };
  // In the vertical leg and in the horizontal leg: 0.11 from the walls, less the probe's
  // half-size.
  place(0, 0, 0.25);
  EXPECT_NEAR(world.clearance(1.0), 0.10, 1e-6);
  place(0.25, 0, 0);
  EXPECT_NEAR(world.clearance(1.0), 0.10, 1e-6);
  // Inside the cube's solid part, and above the plate.
  place(0, 0.25, -0.25);
  EXPECT_TRUE(world.inCollision());
  place(0.6, 0.6, 0.6);
  EXPECT_NEAR(world.clearance(1.0), 0.6 - 0.45 - 0.01, 1e-6);
}

}  // namespace
}  // namespace defvol::app
