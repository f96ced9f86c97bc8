// `defvol render PATH_JSON --out DIR`: frames and the snapshot figure of a planned path.
// `defvol run [SCENARIO] --out DIR`: plan, then render, in one go.

#include <fmt/core.h>
#include <unistd.h>

#include <filesystem>

#include "app/commands.h"
#include "app/interrupt.h"
#include "app/plan_pipeline.h"
#include "app/render_options.h"
#include "output/dense_path.h"
#include "output/figures.h"
#include "output/gltf_scene.h"
#include "output/path_file.h"
#include "output/render_pipeline.h"
#include "render/png_io.h"
#include "scenario/scenario_loader.h"

namespace defvol::app {

namespace fs = std::filesystem;

namespace {

struct RenderCommandOptions {
  std::string path_json;
  std::string scenario;
  std::string out;
  RenderFlags flags;
};

struct RunOptions {
  std::string scenario;
  std::string out;
  std::uint64_t seed = 0;
  double time_limit = 0.0;
  int threads = 0;  ///< 0: every core
  RenderFlags flags;
};

Result<std::unique_ptr<render::SceneRenderer>> makeRenderer(const RenderFlags& flags) {
  return render::SceneRenderer::create(rendererSettings(flags));
}

void frameProgress(int done, int total) {
  if (!isatty(fileno(stderr)))
    return;
  fmt::print(stderr, "\rframes {:5}/{}", done, total);
  if (done == total)
    fmt::print(stderr, "\n");
  std::fflush(stderr);
}

/// The frames as one .glb (--gltf). Returns the exit code.
int writeGltf(const Scenario& sc, const Lattice& lattice, const std::vector<Positions>& frames,
              const RenderOptions& ro, const std::string& file) {
  const double strain = ro.strain_colours ? sc.problem.limits.strain : 0.0;
  const GltfScene scene = pathGltfScene(sc, lattice, frames, strain, kFramesPerSecond);
  if (auto ok = writeGlb(scene, file); !ok)
    return badInput("--gltf: " + ok.error().message);
  std::error_code ec;
  const auto bytes = fs::file_size(file, ec);
  fmt::print("wrote {} ({} frames at {} frames/s, {} obstacle{}{}, {:.0f} kB)\n", file,
             frames.size(), kFramesPerSecond, sc.obstacles.size(),
             sc.obstacles.size() == 1 ? "" : "s", strain > 0.0 ? ", strain colours" : "",
             ec ? 0.0 : double(bytes) / 1e3);
  return 0;
}

/// The .glb (when asked for), the frames (unless turned off) and the snapshot figure of a path
/// into out. Prints what it wrote.
int renderPathOutputs(render::SceneRenderer& renderer, const Scenario& sc, const Lattice& lattice,
                      const DensePath& path, const RenderOptions& ro, const RenderFlags& flags,
                      const std::string& out) {
  // The glTF holds the same frames as the PNGs: resampled once for both.
  ResampleStats stats;
  std::vector<Positions> frames;
  if (!flags.no_frames || !flags.gltf.empty())
    frames = resamplePath(lattice, path, ro.frames, &stats);
  if (!flags.gltf.empty()) {
    if (const int code = writeGltf(sc, lattice, frames, ro, flags.gltf); code != 0)
      return code;
  }
  if (!flags.no_frames) {
    FramesSpec spec;
    spec.frames = ro.frames;
    spec.width = ro.width;
    spec.height = ro.height;
    spec.strain_range = ro.strain_colours ? sc.problem.limits.strain : 0.0;
    spec.video = !flags.no_video;
    spec.progress = frameProgress;
    const InterruptScope interrupt;
    spec.stop = &InterruptScope::flag();
    Result<FramesSummary> written = writeFrames(renderer, sc, lattice, frames, spec, out);
    if (!written && InterruptScope::raised()) {
      fmt::print(stderr, "defvol: {}\n", written.error().message);
      return 1;  // as an interrupted plan
    }
    if (!written)
      return badInput(written.error().message);
    const FramesSummary& w = written.value();
    fmt::print(
        "wrote {} frames ({}x{}) to {} in {:.1f} s: {} on path states, {} re-minimized between "
        "states{}\n",
        w.written, ro.width, ro.height, (fs::path(out) / "frames").string(), w.seconds, stats.exact,
        stats.reminimized,
        stats.blended ? fmt::format(", {} blended (re-minimization failed)", stats.blended) : "");
    if (!w.video.empty())
      fmt::print("wrote {}\n", w.video);
    else if (!w.video_note.empty())
      fmt::print("{}\n", w.video_note);
  }
  const FigureSpec spec = pathSnapshots(sc, lattice, path, ro);
  const render::Image figure = drawFigure(renderer, sc, lattice, spec);
  if (figure.empty())
    return badInput(renderer.lastError());
  const std::string snapshot = (fs::path(out) / "snapshots.png").string();
  if (auto ok = render::writePng(snapshot, figure); !ok)
    return badInput(ok.error().message);
  fmt::print("wrote {} ({} states, {})\n", snapshot, spec.states.size(),
             ro.snapshot_style == RenderOptions::SnapshotStyle::kOverlay ? "overlaid" : "panels");
  return 0;
}

int runRender(const RenderCommandOptions& o) {
  if (auto ok = checkGltfTarget(o.flags.gltf); !ok)
    return badInput(ok.error().message);
  Result<DensePath> path = readPathFile(o.path_json);
  if (!path)
    return badInput(path.error().message);
  const DensePath& p = path.value();
  std::string scenario_file = o.scenario.empty() ? p.scenario_file : o.scenario;
  if (scenario_file.empty()) {
    return badInput(o.path_json +
                    " does not name its scenario file (written by an older defvol?); pass "
                    "--scenario FILE");
  }
  Result<Scenario> loaded = loadScenarioShowingProgress(scenario_file);
  if (!loaded) {
    return badInput(loaded.error().message + (o.scenario.empty()
                                                  ? " (the scenario named in " + o.path_json +
                                                        "; pass --scenario FILE for another)"
                                                  : ""));
  }
  const Scenario& sc = loaded.value();
  if (sc.problem.object.dims != p.dims) {
    return badInput(fmt::format(
        "{} holds a {}x{}x{} lattice but {} describes a {}x{}x{} one: render a path with the "
        "scenario it was planned for (--scenario FILE)",
        o.path_json, p.dims[0], p.dims[1], p.dims[2], sc.path, sc.problem.object.dims[0],
        sc.problem.object.dims[1], sc.problem.object.dims[2]));
  }
  Result<Lattice> lattice = Lattice::create(sc.problem.object);
  assert(lattice.ok());
  auto renderer = makeRenderer(o.flags);
  if (!renderer)
    return badInput(renderer.error().message);
  std::error_code ec;
  fs::create_directories(o.out, ec);
  if (ec)
    return badInput("--out: cannot create the folder " + o.out + ": " + ec.message());
  const RenderOptions ro = applyRenderFlags(sc.render, o.flags);
  return renderPathOutputs(*renderer.value(), sc, lattice.value(), p, ro, o.flags, o.out);
}

int runRun(const RunOptions& o, const CLI::App& cmd) {
  if (auto ok = checkGltfTarget(o.flags.gltf); !ok)
    return badInput(ok.error().message);
  std::string scenario_file = o.scenario;
  if (scenario_file.empty()) {
    const std::string dir = shippedScenarioDir();
    if (dir.empty()) {
      return badInput(
          "no scenario given and the shipped scenarios are not found (looked beside the binary "
          "and in the source tree); pass a scenario file, e.g. scenarios/cable_frame.yaml");
    }
    scenario_file = (fs::path(dir) / "cable_frame.yaml").string();
    fmt::print("no scenario given: running the built-in default, {}\n", scenario_file);
  }
  Result<Scenario> loaded = loadScenarioShowingProgress(scenario_file);
  if (!loaded)
    return badInput(loaded.error().message);
  const Scenario& sc = loaded.value();
  if (sc.kind == Scenario::Kind::kShapes && !o.flags.gltf.empty()) {
    return badInput("--gltf: " + sc.path +
                    " is a shapes scenario: it has no path to animate; drop --gltf");
  }
  const std::string out = o.out.empty() ? (fs::path("out") / sc.name).string() : o.out;
  Result<Lattice> lattice = Lattice::create(sc.problem.object);
  assert(lattice.ok());
  const RenderOptions ro = applyRenderFlags(sc.render, o.flags);
  // The renderer first: a machine that cannot render learns so before minutes of planning.
  auto renderer = makeRenderer(o.flags);
  if (!renderer)
    return badInput(renderer.error().message);
  std::error_code ec;
  fs::create_directories(out, ec);
  if (ec)
    return badInput("--out: cannot create the folder " + out + ": " + ec.message());

  if (sc.kind == Scenario::Kind::kShapes) {
    fmt::print("[1/2] minimizing {} shape(s) of {}\n", sc.shapes.size(), sc.name);
    Result<FigureSpec> spec = shapeFigure(sc, lattice.value(), ro, false);
    if (!spec) {
      fmt::print("{}\n", spec.error().message);
      return 1;
    }
    fmt::print("[2/2] rendering the figure\n");
    const std::string snapshot = (fs::path(out) / "snapshots.png").string();
    const render::Image figure = drawFigure(*renderer.value(), sc, lattice.value(), spec.value());
    if (figure.empty())
      return badInput(renderer.value()->lastError());
    if (auto ok = render::writePng(snapshot, figure); !ok)
      return badInput(ok.error().message);
    fmt::print("wrote {}\npictures: {} (a shapes scenario has no path, so no frames)\n", snapshot,
               snapshot);
    return 0;
  }

  PlannerSettings settings = sc.planner;
  if (cmd.count("--seed"))
    settings.seed = o.seed;
  if (cmd.count("--time-limit"))
    settings.time_limit = o.time_limit;
  settings.threads = threadCount(o.threads);
  fmt::print("[1/2] planning {} (time limit {:g} s, seed {})\n", sc.name, settings.time_limit,
             settings.seed);
  std::fflush(stdout);
  const PlanRun planned = planAndWrite(sc, settings, out);
  if (planned.exit_code != 0) {
    if (planned.exit_code == 1)
      fmt::print("no path, so nothing to render (see {})\n",
                 (fs::path(out) / "report.json").string());
    return planned.exit_code;
  }
  fmt::print("[2/2] rendering {} frames and the snapshot figure ({}x{})\n",
             o.flags.no_frames ? 0 : ro.frames, ro.width, ro.height);
  std::fflush(stdout);
  const DensePath path = densePath(planned.result.path, sc.problem.object);
  const int code =
      renderPathOutputs(*renderer.value(), sc, lattice.value(), path, ro, o.flags, out);
  if (code == 0) {
    fmt::print("pictures: {}{}\n", (fs::path(out) / "snapshots.png").string(),
               o.flags.no_frames ? ""
                                 : fmt::format(" and {}/frame_0000.png … frame_{:04}.png",
                                               (fs::path(out) / "frames").string(), ro.frames - 1));
  }
  return code;
}

}  // namespace

Runner addRenderCommand(CLI::App& parent) {
  auto opts = std::make_shared<RenderCommandOptions>();
  CLI::App* cmd = parent.add_subcommand(
      "render",
      "Render a planned path (path.json from plan or run): DIR/frames/frame_0000.png onwards, "
      "the path resampled at even spacing; DIR/snapshots.png, several states in one figure; "
      "DIR/animation.mp4 when ffmpeg is installed. Exit 0 on success, 2 for bad input.");
  cmd->add_option("path", opts->path_json, "path.json written by defvol plan or run")->required();
  cmd->add_option("--out", opts->out, "output folder")->required();
  cmd->add_option("--scenario", opts->scenario,
                  "the scenario the path was planned for (default: the one path.json names)");
  addRenderFlags(*cmd, opts->flags, true);
  return [opts]() -> int { return runRender(*opts); };
}

Runner addRunCommand(CLI::App& parent) {
  auto opts = std::make_shared<RunOptions>();
  CLI::App* cmd = parent.add_subcommand(
      "run",
      "Plan a scenario and render it in one go: DIR/report.json, DIR/path.json, DIR/frames/, "
      "DIR/snapshots.png (and DIR/animation.mp4 with ffmpeg). Without a scenario, runs the "
      "built-in cable_frame. A shapes scenario gets its minimized shapes in snapshots.png. Exit "
      "0 with pictures, 1 with no path, 2 for bad input.");
  cmd->add_option("scenario", opts->scenario, "the scenario file (default: cable_frame)");
  cmd->add_option("--out", opts->out, "output folder (default: out/NAME)");
  cmd->add_option("--seed", opts->seed, "random seed, at least 1 (default: the scenario's)")
      ->check(seedRange());
  cmd->add_option("--time-limit", opts->time_limit, "planning seconds (default: the scenario's)")
      ->check(timeLimitRange());
  addThreadsOption(*cmd, opts->threads);
  addRenderFlags(*cmd, opts->flags, true);
  return [opts, cmd]() -> int { return runRun(*opts, *cmd); };
}

}  // namespace defvol::app
