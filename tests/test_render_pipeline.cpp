// The pipelines around the renderer (app/): a path's resampling for frames, the scene built from
// a scenario (floor slab, clamps and arrows), the figure's panel layout.
#include <gtest/gtest.h>

#include "output/dense_path.h"
#include "output/render_scene.h"
#include "render/figure.h"
#include "scenario/scenario_loader.h"
#include "sim/initial_guess.h"
#include "sim/shape_solver.h"

namespace {

using namespace defvol;
using namespace defvol;

/// A dense path by continuation: face B swung from straight ahead to 60° in small steps, every
/// state checked to be a small step from the one before (a planner's dense path).
DensePath swingPath(const Lattice& lat, int steps) {
  DensePath p;
  p.dims = lat.settings().dims;
  p.spacing = lat.spacing();
  Configuration c;
  c.pose = Eigen::Isometry3d(Eigen::Translation3d(0.1, 0.2, 0.3));
  Positions X = lat.rest();
  ShapeSolver solver(lat, SolverSettings{});
  for (int i = 0; i <= steps; ++i) {
    const double a = 1.0471975511965976 * i / steps;
    // Face B where a circular arc as long as the pipe ends: bent, never compressed, so the
    // continuation follows one smooth branch (no snap-through).
    const double L = lat.length();
    const double chord = a > 0 ? L * std::sin(0.5 * a) / (0.5 * a) : L;
    c.constraint = {chord * std::cos(0.5 * a), chord * std::sin(0.5 * a), 0.0, a, 0.0};
    const SolveResult r = solver.solve(c.constraint.fixedMasses(lat), X);
    EXPECT_TRUE(r.converged()) << i;
    if (i > 0) {
      EXPECT_LT((r.positions - X).rowwise().norm().maxCoeff(), 0.5 * lat.spacing()[0]) << i;
    }
    X = r.positions;
    Positions W(X.rows(), 3);
    for (Eigen::Index m = 0; m < X.rows(); ++m)
      W.row(m) = (c.pose * X.row(m).transpose()).transpose();
    p.configurations.push_back(c);
    p.world.push_back(W);
  }
  return p;
}

Lattice smallLattice() {
  LatticeSettings s;
  s.dims = {8, 2, 2};
  s.spacing = {0.05, 0.03, 0.03};
  s.material = materialFromYoungPoisson(2e6, 0.3).value();
  return Lattice::create(s).value();
}

TEST(Resample, EndsOnThePathsEndsEvenSpacingAndReminimizedInBetween) {
  const Lattice lat = smallLattice();
  const DensePath path = swingPath(lat, 48);
  ResampleStats stats;
  const std::vector<Positions> frames = resamplePath(lat, path, 7, &stats);
  ASSERT_EQ(frames.size(), 7u);

  EXPECT_EQ(frames.front(), path.world.front());
  EXPECT_EQ(frames.back(), path.world.back());
  EXPECT_EQ(stats.exact + stats.reminimized + stats.blended, 7);
  EXPECT_GE(stats.reminimized, 3);
  EXPECT_EQ(stats.blended, 0);
  // Even spacing: consecutive frames move the masses by about the same largest amount.
  std::vector<double> steps;
  for (size_t i = 1; i < frames.size(); ++i)
    steps.push_back((frames[i] - frames[i - 1]).rowwise().norm().maxCoeff());
  const double total = arcLength(path).back();
  for (double s : steps)
    EXPECT_NEAR(s, total / 6, 0.25 * total / 6);
  // One sample: the first state. A path of one state: that state, every time.
  EXPECT_EQ(resamplePath(lat, path, 1).front(), path.world.front());
  DensePath single = path;
  single.world.resize(1);
  single.configurations.resize(1);
  for (const Positions& X : resamplePath(lat, single, 4))
    EXPECT_EQ(X, path.world.front());
}

TEST(Resample, AFailedReminimizationFallsBackToTheBlend) {
  const Lattice lat = smallLattice();
  DensePath path = swingPath(lat, 48);
  // Configurations that do not match the shapes: re-minimized shapes land far from both
  // neighbours, so the sample takes the blend of the positions.
  for (Configuration& c : path.configurations)
    c.constraint = {0.3 * lat.length(), 0.0, 0.0, 3.0, 0.0};
  ResampleStats stats;
  const std::vector<Positions> frames = resamplePath(lat, path, 9, &stats);
  EXPECT_GT(stats.blended, 0);
  for (const Positions& X : frames)
    EXPECT_TRUE(X.allFinite());
}

TEST(SceneFromScenario, FloorSlabClampsAndArrows) {
  Result<Scenario> cable = loadScenario(std::string(SCENARIO_DIR) + "/cable_frame.yaml");
  ASSERT_TRUE(cable.ok()) << cable.error().message;
  const auto floor = floorObstacle(cable.value());
  ASSERT_TRUE(floor.has_value());
  EXPECT_EQ(cable.value().obstacles[*floor].name, "ground");
  EXPECT_FALSE(sceneObstacles(cable.value())[*floor].casts_shadow);
  Result<Scenario> post = loadScenario(std::string(SCENARIO_DIR) + "/small_post.yaml");
  ASSERT_TRUE(post.ok());
  EXPECT_FALSE(floorObstacle(post.value()).has_value());

  Result<Scenario> plate = loadScenario(std::string(SCENARIO_DIR) + "/plate_poke.yaml");
  ASSERT_TRUE(plate.ok());
  const Lattice lat = Lattice::create(plate.value().problem.object).value();
  // Two held faces, one poked mass: two clamps and an arrow.
  EXPECT_EQ(constraintMarks(lat, plate.value().shapes.front()).size(), 3u);
  Result<Scenario> pipe = loadScenario(std::string(SCENARIO_DIR) + "/pipe_compress.yaml");
  ASSERT_TRUE(pipe.ok());
  const Lattice pipe_lat = Lattice::create(pipe.value().problem.object).value();
  EXPECT_EQ(constraintMarks(pipe_lat, pipe.value().shapes.front()).size(), 2u);
}

TEST(FigureLayout, PanelsFollowTheContentsShape) {
  const render::PanelLayout wide = render::panelLayout(2, 1280, 720, 4.0);
  EXPECT_EQ(wide.columns, 1);
  EXPECT_EQ(wide.rows, 2);
  const render::PanelLayout square = render::panelLayout(6, 1280, 720, 1.0);
  EXPECT_EQ(square.columns * square.rows, 6);
  EXPECT_EQ(square.columns, 3);
  const render::PanelLayout tall = render::panelLayout(2, 1280, 720, 0.5);
  EXPECT_EQ(tall.columns, 2);
}

}  // namespace
