// The pipelines around the renderer (app/): a path's resampling for frames, the scene built from
// a scenario (floor slab, clamps and arrows), the figure's panel layout, the frames on disk.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iterator>

#include "body/initial_guess.h"
#include "output/dense_path.h"
#include "output/render_pipeline.h"
#include "output/render_scene.h"
#include "render/figure.h"
#include "render/png_io.h"
#include "scenario/scenario_loader.h"
#include "solve/shape_solver.h"
#include "tests/scratch_files.h"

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

// ---- frames on disk ---------------------------------------------------------------------------

namespace fs = std::filesystem;

fs::path scratchDir(const std::string& name) {
  return test::scratchDir("pipeline", name);
}
using test::slurp;

/// small_post's start shape (the Hermite guess, posed) moved a little further each frame: what
/// is drawn matters here, not the physics.
///   returns #count states, each #N by 3 world positions
std::vector<Positions> slidingFrames(const Scenario& sc, const Lattice& lat, int count) {
  const Positions X = hermiteGuess(lat, sc.problem.start.constraint);
  std::vector<Positions> frames;
  for (int f = 0; f < count; ++f) {
    Positions W(X.rows(), 3);
    for (Eigen::Index m = 0; m < X.rows(); ++m)
      W.row(m) = (sc.problem.start.pose * X.row(m).transpose()).transpose() +
                 Eigen::RowVector3d(0.01 * f, 0.005 * f, 0.0);
    frames.push_back(std::move(W));
  }
  return frames;
}

struct FramesFixture {
  Scenario sc;
  Lattice lat;
  std::vector<Positions> frames;
  std::unique_ptr<render::SceneRenderer> renderer;
};

FramesFixture framesFixture(int count) {
  Result<Scenario> sc = loadScenario(std::string(SCENARIO_DIR) + "/small_post.yaml");
  EXPECT_TRUE(sc.ok());
  Lattice lat = Lattice::create(sc.value().problem.object).value();
  std::vector<Positions> frames = slidingFrames(sc.value(), lat, count);
  auto made = render::SceneRenderer::create(render::RendererSettings{});
  EXPECT_TRUE(made.ok()) << (made.ok() ? "" : made.error().message);
  return {std::move(sc).value(), std::move(lat), std::move(frames),
          made.ok() ? std::move(made).value() : nullptr};
}

FramesSpec smallFrames(int count) {
  FramesSpec spec;
  spec.frames = count;
  spec.width = 96;
  spec.height = 72;
  spec.strain_range = 0.05;  // the legend is drawn on each frame too
  spec.video = false;
  return spec;
}

// The encoders run beside the drawing, yet every frame's bytes are those of the serial path:
// encoding is a function of the image alone.
TEST(WriteFrames, TheBytesDoNotDependOnTheNumberOfEncoderThreads) {
  constexpr int kFrames = 7;
  FramesFixture fx = framesFixture(kFrames);
  ASSERT_TRUE(fx.renderer);
  std::vector<std::vector<std::string>> runs;
  for (const int threads : {0, 1, 2}) {
    FramesSpec spec = smallFrames(kFrames);
    spec.encoder_threads = threads;
    const fs::path out = scratchDir("threads_" + std::to_string(threads));
    Result<FramesSummary> w = writeFrames(*fx.renderer, fx.sc, fx.lat, fx.frames, spec, out);
    ASSERT_TRUE(w.ok()) << w.error().message;
    EXPECT_EQ(w.value().written, kFrames);
    std::vector<std::string> bytes;
    for (int f = 0; f < kFrames; ++f) {
      char name[32];
      std::snprintf(name, sizeof name, "frame_%04d.png", f);
      bytes.push_back(slurp(out / "frames" / name));
      ASSERT_FALSE(bytes.back().empty()) << name;
    }
    EXPECT_FALSE(fs::exists(out / "frames" / "frame_0007.png"));
    runs.push_back(std::move(bytes));
  }
  EXPECT_NE(runs[0][0], runs[0][kFrames - 1]) << "the frames should differ";
  for (size_t r = 1; r < runs.size(); ++r) {
    for (int f = 0; f < kFrames; ++f)
      EXPECT_EQ(runs[r][size_t(f)], runs[0][size_t(f)]) << "run " << r << ", frame " << f;
  }
}

// A frame that cannot be written (a folder with a file inside holds its name): the error names
// it and no frame is left, neither before it nor after it.
TEST(WriteFrames, AFrameThatCannotBeWrittenLeavesNoFrameAndSaysWhich) {
  FramesFixture fx = framesFixture(6);
  ASSERT_TRUE(fx.renderer);
  for (const int threads : {0, 2}) {
    const fs::path out = scratchDir("blocked_" + std::to_string(threads));
    fs::create_directories(out / "frames" / "frame_0003.png");
    std::ofstream(out / "frames" / "frame_0003.png" / "keep") << "x";
    FramesSpec spec = smallFrames(6);
    spec.encoder_threads = threads;
    Result<FramesSummary> w = writeFrames(*fx.renderer, fx.sc, fx.lat, fx.frames, spec, out);
    ASSERT_FALSE(w.ok());
    EXPECT_NE(w.error().message.find("frame_0003.png"), std::string::npos) << w.error().message;
    for (const auto& e : fs::directory_iterator(out / "frames")) {
      if (e.path().filename() != "frame_0003.png")
        ADD_FAILURE() << threads << " threads: left behind " << e.path();
    }
  }
}

}  // namespace
