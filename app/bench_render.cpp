// `defvol bench render [SCENARIO]`: frames per second of the renderer on a scenario's scene, and of
// putting frames on disk, the old path against the new in one run.

#include <fmt/core.h>
#include <unistd.h>

#include <algorithm>
#include <ctime>
#include <filesystem>
#include <thread>
#include <utility>

#include "app/commands.h"
#include "app/render_options.h"
#include "body/initial_guess.h"
#include "core/stopwatch.h"
#include "output/render_pipeline.h"
#include "output/render_scene.h"
#include "planning/configuration.h"
#include "render/png_io.h"
#include "render/scene_renderer.h"
#include "scenario/scenario_loader.h"
#include "solve/shape_solver.h"

namespace defvol::app {

namespace fs = std::filesystem;

namespace {

struct BenchRenderOptions {
  std::string scenario;
  int frames = 120;
  int width = 1280, height = 720;
  int samples = 4;
  bool no_shadows = false;
  int png_frames = 10;       ///< kept to time the encoding alone
  int encoder_threads = -1;  ///< the new path's; -1 one per core
};

/// Shapes to animate: continuation from the start's constraint to the goal's (the straight line
/// in constraint space; collisions do not matter here), each shape posed in the world.
///   returns #frames (at most 40) states, each #N by 3
std::vector<Positions> animatedShapes(const Scenario& sc, const Lattice& lattice, int frames) {
  const int shapes = std::max(2, std::min(frames, 40));
  std::vector<Positions> states;
  ShapeSolver solver(lattice, SolverSettings{});
  Positions X = hermiteGuess(lattice, sc.problem.start.constraint);
  for (int i = 0; i < shapes; ++i) {
    const Configuration c = interpolate(sc.problem.start, sc.problem.goal, double(i) / (shapes - 1),
                                        sc.problem.bounds.circularTheta());
    const SolveResult r = solver.solve(c.constraint.fixedMasses(lattice), X);
    if (r.converged())
      X = r.positions;
    Positions W(X.rows(), 3);
    for (Eigen::Index m = 0; m < X.rows(); ++m)
      W.row(m) = (c.pose * X.row(m).transpose()).transpose();
    states.push_back(std::move(W));
  }
  return states;
}

/// The process's CPU seconds so far, every thread's (llvmpipe's and the encoders' included):
/// per frame, a figure that does not depend on what else shares the cores, unlike frames/s.
double processCpuSeconds() {
  return double(std::clock()) / CLOCKS_PER_SEC;
}

/// A frames-to-disk measurement: wall rate and CPU per frame.
struct DiskRate {
  double frames_per_second = 0.0;
  double cpu_ms_per_frame = 0.0;
};

/// Encodes the kept frames on this thread with `png`: ms per frame and KB per frame.
std::pair<double, double> encodeCost(const std::vector<render::Image>& kept,
                                     const render::PngOptions& png) {
  double bytes = 0.0;
  const Stopwatch watch;
  for (const render::Image& image : kept)
    bytes += double(render::encodePng(image, png).value().size());
  return {1e3 * watch.seconds() / double(kept.size()), bytes / 1e3 / double(kept.size())};
}

/// The frames-to-disk rate through writeFrames (the real pipeline, no MP4) into a temporary
/// folder, removed after.
Result<DiskRate> framesToDisk(render::SceneRenderer& renderer, const Scenario& sc,
                              const Lattice& lattice, const std::vector<Positions>& frames,
                              const BenchRenderOptions& o, const FramesSpec& base) {
  const fs::path dir =
      fs::temp_directory_path() / ("defvol_bench_render_" + std::to_string(::getpid()));
  FramesSpec spec = base;
  spec.frames = int(frames.size());
  spec.width = o.width;
  spec.height = o.height;
  spec.video = false;
  const double cpu = processCpuSeconds();
  const Stopwatch watch;
  Result<FramesSummary> written = writeFrames(renderer, sc, lattice, frames, spec, dir.string());
  const double seconds = watch.seconds();
  const double cpu_seconds = processCpuSeconds() - cpu;
  std::error_code ec;
  fs::remove_all(dir, ec);
  if (!written)
    return written.error();
  const double n = double(frames.size());
  return DiskRate{n / seconds, 1e3 * cpu_seconds / n};
}

/// The old path (each frame encoded at zlib level 2 with libpng's adaptive filters, as RGBA,
/// and written before the next is drawn) against the new (no filter, RGB, encoders on threads
/// beside the drawing), in the same run so the ratio means something on a shared machine.
Status timeFramesToDisk(render::SceneRenderer& renderer, const Scenario& sc, const Lattice& lattice,
                        const std::vector<Positions>& frames,
                        const std::vector<render::Image>& kept, const BenchRenderOptions& o) {
  FramesSpec old_path;
  old_path.png.adaptive_filters = true;
  old_path.png.opaque_as_rgb = false;
  old_path.encoder_threads = 0;
  FramesSpec new_path;
  new_path.encoder_threads = o.encoder_threads;
  const auto [old_ms, old_kb] = encodeCost(kept, old_path.png);
  const auto [new_ms, new_kb] = encodeCost(kept, new_path.png);
  Result<DiskRate> old_rate = framesToDisk(renderer, sc, lattice, frames, o, old_path);
  if (!old_rate)
    return old_rate.error();
  Result<DiskRate> new_rate = framesToDisk(renderer, sc, lattice, frames, o, new_path);
  if (!new_rate)
    return new_rate.error();
  const int threads = o.encoder_threads >= 0
                          ? o.encoder_threads
                          : std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
  const DiskRate& before = old_rate.value();
  const DiskRate& after = new_rate.value();
  fmt::print(
      "  frames to disk, old path (zlib level 2, adaptive filters, RGBA, serial; PNG {:.1f} ms, "
      "{:.0f} kB per frame): {:.1f} frames/s, CPU {:.1f} ms per frame\n",
      old_ms, old_kb, before.frames_per_second, before.cpu_ms_per_frame);
  fmt::print(
      "  frames to disk, new path (zlib level 2, no filter, RGB, {} encoder thread{}; PNG {:.1f} "
      "ms, {:.0f} kB per frame): {:.1f} frames/s, CPU {:.1f} ms per frame; {:.2f}x the old "
      "path\n",
      threads, threads == 1 ? "" : "s", new_ms, new_kb, after.frames_per_second,
      after.cpu_ms_per_frame, after.frames_per_second / before.frames_per_second);
  return Ok{};
}

int runBenchRender(const BenchRenderOptions& o) {
  std::string file = o.scenario;
  if (file.empty()) {
    const std::string dir = shippedScenarioDir();
    if (dir.empty())
      return badInput("the shipped scenarios are not found; pass a scenario file");
    file = (fs::path(dir) / "cable_frame.yaml").string();
  }
  Result<Scenario> loaded = loadScenarioShowingProgress(file);
  if (!loaded)
    return badInput(loaded.error().message);
  const Scenario& sc = loaded.value();
  if (sc.kind != Scenario::Kind::kPlan)
    return badInput(sc.path + ": bench render needs a plan scenario (start and goal)");
  Result<Lattice> lattice_result = Lattice::create(sc.problem.object);
  const Lattice& lattice = lattice_result.value();
  const std::vector<Positions> states = animatedShapes(sc, lattice, o.frames);

  render::RendererSettings settings;
  settings.samples = o.samples;
  settings.shadows = !o.no_shadows;
  auto made = render::SceneRenderer::create(settings);
  if (!made)
    return badInput(made.error().message);
  render::SceneRenderer& renderer = *made.value();
  const std::vector<render::SceneObstacle> obstacles = sceneObstacles(sc);
  renderer.setObstacles(obstacles);
  renderer.setBody(bodyGrid(lattice));
  const render::View view = sceneView(sc, obstacles, states, o.width, o.height);

  fmt::print("bench render {}: {}x{}, {}x MSAA, shadows {}, {} frames\n", sc.name, o.width,
             o.height, renderer.samples(), o.no_shadows ? "off" : "on", o.frames);
  fmt::print("  {}\n", renderer.description());
  std::fflush(stdout);
  // Warm-up: llvmpipe compiles the shaders on the first draws.
  const Stopwatch warmup_watch;
  for (int i = 0; i < 3; ++i) {
    render::LatticeDrawing d;
    setDrawnShape(lattice, states[size_t(i) % states.size()], view.strain_range, d);
    (void)renderer.render(view, {d});
  }
  const double warmup = warmup_watch.seconds();
  double draw = 0.0, readback = 0.0;
  std::vector<render::Image> kept;
  render::Image image;
  std::vector<render::LatticeDrawing> drawing(1);
  const double cpu = processCpuSeconds();
  const Stopwatch watch;
  for (int f = 0; f < o.frames; ++f) {
    setDrawnShape(lattice, states[size_t(f) % states.size()], view.strain_range, drawing[0]);
    renderer.render(view, drawing, image);
    draw += renderer.lastTimings().draw;
    readback += renderer.lastTimings().readback;
    if (int(kept.size()) < o.png_frames)
      kept.push_back(image);
  }
  const double total = watch.seconds();
  const double cpu_ms = 1e3 * (processCpuSeconds() - cpu) / o.frames;
  fmt::print("  warm-up (shader compilation, first 3 frames) {:.2f} s\n", warmup);
  fmt::print(
      "  render + read back: {:.1f} frames/s ({:.1f} ms per frame: draw {:.1f} ms, "
      "resolve and read back {:.1f} ms, upload and other {:.1f} ms), CPU {:.1f} ms per frame\n",
      o.frames / total, 1e3 * total / o.frames, 1e3 * draw / o.frames, 1e3 * readback / o.frames,
      1e3 * std::max(0.0, total - draw - readback) / o.frames, cpu_ms);
  std::fflush(stdout);
  std::vector<Positions> frames;
  for (int f = 0; f < o.frames; ++f)
    frames.push_back(states[size_t(f) % states.size()]);
  if (Status ok = timeFramesToDisk(renderer, sc, lattice, frames, kept, o); !ok)
    return badInput(ok.error().message);
  return 0;
}

}  // namespace

Runner addBenchRenderCommand(CLI::App& bench) {
  auto opts = std::make_shared<BenchRenderOptions>();
  CLI::App* cmd = bench.add_subcommand(
      "render",
      "Frames per second of the renderer: the scenario's scene (default cable_frame) at "
      "1280x720 with anti-aliasing, the lattice changing shape every frame; then the cost of "
      "putting frames on disk as PNGs, the old path against the new, in one run.");
  cmd->add_option("scenario", opts->scenario, "a plan scenario (default: cable_frame)");
  cmd->add_option("--frames", opts->frames, "frames to time (default 120)")
      ->check(CLI::Range(1, 100000));
  cmd->add_option("--width", opts->width, "default 1280")->check(CLI::Range(16, 8192));
  cmd->add_option("--height", opts->height, "default 720")->check(CLI::Range(16, 8192));
  cmd->add_option("--samples", opts->samples, "MSAA samples (default 4)")
      ->check(CLI::IsMember({1, 2, 4, 8}));
  cmd->add_flag("--no-shadows", opts->no_shadows, "without the shadow pass");
  cmd->add_option("--encoder-threads", opts->encoder_threads,
                  "PNG encoder threads of the new frames-to-disk path (default: one per core)")
      ->check(CLI::Range(0, 64));
  return [opts]() -> int { return runBenchRender(*opts); };
}

}  // namespace defvol::app
