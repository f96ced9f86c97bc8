// `defvol figures --out DIR`: the paper's figures, regenerated headlessly (Fig. 3 to 6).

#include <fmt/core.h>

#include <filesystem>
#include <set>

#include "app/commands.h"
#include "app/interrupt.h"
#include "app/render_options.h"
#include "body/initial_guess.h"
#include "core/stopwatch.h"
#include "output/figures.h"
#include "output/path_file.h"
#include "render/png_io.h"
#include "scenario/scenario_loader.h"
#include "scenario/scenario_world.h"

namespace defvol::app {

namespace fs = std::filesystem;

namespace {

struct FiguresOptions {
  std::string out;
  std::string scenarios;
  std::vector<int> only;
  std::string l_hole_path;
  double l_hole_time = 0.0;  ///< 0: the scenario's time limit
  RenderFlags flags;
};

struct Made {
  std::string file;
  std::string note;
};

/// Plans quietly; the dense path, or none.
std::optional<DensePath> planQuietly(const Scenario& sc, double time_limit, double* seconds) {
  PlannerSettings settings = sc.planner;
  if (time_limit > 0.0)
    settings.time_limit = std::min(settings.time_limit, time_limit);
  PlanCallbacks callbacks;
  callbacks.stop = &InterruptScope::flag();
  const PlanResult r = planScenario(sc, settings, callbacks);
  *seconds = r.report.seconds;
  if (r.report.status != PlanStatus::kSolved)
    return std::nullopt;
  return densePath(r.path, sc.problem.object);
}

/// A configuration's minimized shape in the world (the Hermite guess when it does not converge).
Positions shapeInWorld(const Lattice& lattice, const Configuration& c) {
  const SolveResult r =
      minimize(lattice, c.constraint.fixedMasses(lattice), hermiteGuess(lattice, c.constraint));
  const Positions& X = r.positions;
  Positions W(X.rows(), 3);
  for (Eigen::Index m = 0; m < X.rows(); ++m)
    W.row(m) = (c.pose * X.row(m).transpose()).transpose();
  return W;
}

const char* const kFigureFiles[] = {"plate_poke", "pipe_compress", "cable_frame", "l_hole"};

/// Fig. 3 and 4: a shapes scenario's minimized shapes, captioned.
Result<FigureSpec> shapesFigureSpec(int fig, const Scenario& sc, const Lattice& lattice,
                                    const RenderOptions& ro) {
  Result<FigureSpec> s = shapeFigure(sc, lattice, ro, fig == 4);
  if (!s)
    return s;
  FigureSpec spec = std::move(s).value();
  spec.caption = fig == 3 ? "Fig. 3:  A thick plate held on two opposite sides (clamps) and "
                            "poked on its top face (arrow): the minimum-energy shape"
                          : "Fig. 4:  A pipe whose ends are pushed together by 8 %: (a) the "
                            "initial guess, straight, (b) after minimization, buckled";
  return spec;
}

/// Fig. 5 and 6: snapshots along a path planned now (Fig. 6's may be given), or the start and
/// the goal, said plainly, when no path was found. `note` says where the path came from.
Result<FigureSpec> pathFigureSpec(int fig, const Scenario& sc, const Lattice& lattice,
                                  const RenderOptions& ro, const FiguresOptions& o,
                                  const std::optional<DensePath>& given, std::string& note) {
  std::optional<DensePath> path;
  double planned = 0.0;
  if (fig == 6 && given) {
    path = given;
    note = "path from " + o.l_hole_path;
  } else {
    fmt::print("Fig. {}: planning {} (at most {:g} s)\n", fig, sc.name,
               fig == 6 && o.l_hole_time > 0.0 ? std::min(o.l_hole_time, sc.planner.time_limit)
                                               : sc.planner.time_limit);
    std::fflush(stdout);
    path = planQuietly(sc, fig == 6 ? o.l_hole_time : 0.0, &planned);
    note = path ? fmt::format("planned in {:.1f} s", planned)
                : fmt::format("no path found in {:.0f} s", planned);
  }
  FigureSpec spec;
  if (!path) {
    spec.width = ro.width;
    spec.height = ro.height;
    spec.states.push_back({shapeInWorld(lattice, sc.problem.start), "start"});
    spec.states.push_back({shapeInWorld(lattice, sc.problem.goal), "goal"});
    spec.caption = fmt::format(
        "Fig. {}:  {}: NO PATH FOUND in {:.0f} s; the start (1, faint) and the goal (2) only", fig,
        sc.name, planned);
    return spec;
  }
  if (fig == 6 && path->dims != sc.problem.object.dims)
    return Error{o.l_hole_path + ": its lattice is not l_hole's"};
  spec = pathSnapshots(sc, lattice, *path, ro);
  spec.caption = fig == 5 ? fmt::format(
                                "Fig. 5:  Snapshots along a path of a cable fixed to a base, "
                                "threaded through the frame ({} states, earlier ones fainter)",
                                spec.states.size())
                          : fmt::format(
                                "Fig. 6:  A pipe through the L-shaped hole inside a cube ({} "
                                "states, earlier ones fainter)",
                                spec.states.size());
  return spec;
}

int runFigures(const FiguresOptions& o) {
  const std::string dir = o.scenarios.empty() ? shippedScenarioDir() : o.scenarios;
  if (dir.empty())
    return badInput("the shipped scenarios are not found; pass --scenarios DIR");
  const std::set<int> wanted =
      o.only.empty() ? std::set<int>{3, 4, 5, 6} : std::set<int>(o.only.begin(), o.only.end());
  // Load everything first: a broken file is reported before anything is drawn or written.
  std::map<int, Scenario> scenarios;
  for (int fig : wanted) {
    Result<Scenario> loaded = loadScenarioShowingProgress(
        (fs::path(dir) / (std::string(kFigureFiles[fig - 3]) + ".yaml")).string());
    if (!loaded)
      return badInput(loaded.error().message);
    scenarios.emplace(fig, std::move(loaded).value());
  }
  std::optional<DensePath> given_l_hole;
  if (!o.l_hole_path.empty()) {
    Result<DensePath> p = readPathFile(o.l_hole_path);
    if (!p)
      return badInput(p.error().message);
    given_l_hole = std::move(p).value();
  }
  auto made = render::SceneRenderer::create(rendererSettings(o.flags));
  if (!made)
    return badInput(made.error().message);
  render::SceneRenderer& renderer = *made.value();
  std::error_code ec;
  fs::create_directories(o.out, ec);
  if (ec)
    return badInput("--out: cannot create the folder " + o.out + ": " + ec.message());

  // Ctrl-C (or SIGTERM) stops after the figure being made, which is not written: the figures
  // before it are whole files, and they stay.
  const InterruptScope interrupt;
  const auto interrupted = [] {
    fmt::print(stderr, "defvol: interrupted; the figures written before it are kept\n");
    return 1;
  };
  for (auto& [fig, sc] : scenarios) {
    if (InterruptScope::raised())
      return interrupted();
    const Stopwatch watch;
    const Lattice lattice = Lattice::create(sc.problem.object).value();
    RenderOptions ro = applyRenderFlags(sc.render, o.flags);
    if (o.flags.width == 0 && o.flags.height == 0) {
      ro.width = 1280;
      ro.height = 720;
    }
    std::string note;
    Result<FigureSpec> spec = fig <= 4
                                  ? shapesFigureSpec(fig, sc, lattice, ro)
                                  : pathFigureSpec(fig, sc, lattice, ro, o, given_l_hole, note);
    if (!spec && fig <= 4) {
      fmt::print("Fig. {}: {}\n", fig, spec.error().message);
      return 1;
    }
    if (!spec)
      return badInput(spec.error().message);
    if (InterruptScope::raised())
      return interrupted();  // a planned figure would show a path cut short, or none
    const std::string file =
        (fs::path(o.out) / fmt::format("fig{}_{}.png", fig, kFigureFiles[fig - 3])).string();
    const render::Image image = drawFigure(renderer, sc, lattice, spec.value());
    if (image.empty())
      return badInput(renderer.lastError());
    if (auto ok = render::writePng(file, image); !ok)
      return badInput(ok.error().message);
    fmt::print("Fig. {}: wrote {} ({:.1f} s{})\n", fig, file, watch.seconds(),
               note.empty() ? "" : ", " + note);
    std::fflush(stdout);
  }
  return 0;
}

}  // namespace

Runner addFiguresCommand(CLI::App& parent) {
  auto opts = std::make_shared<FiguresOptions>();
  CLI::App* cmd = parent.add_subcommand(
      "figures",
      "Regenerate the paper's figures headlessly, one PNG each: Fig. 3 (plate poked), Fig. 4 "
      "(compressed pipe before and after minimization), Fig. 5 (cable around the frame, "
      "planned), Fig. 6 (pipe through the L-shaped hole: planned within --l-hole-time, or from "
      "--l-hole-path; without a path, its start and goal, marked as such).");
  cmd->add_option("--out", opts->out, "output folder")->required();
  cmd->add_option("--only", opts->only, "figure numbers to make (default: 3 4 5 6)")
      ->check(CLI::Range(3, 6))
      ->delimiter(',');
  cmd->add_option("--scenarios", opts->scenarios,
                  "folder of the paper's scenarios (default: the shipped ones)");
  cmd->add_option("--l-hole-path", opts->l_hole_path,
                  "Fig. 6 from this path.json instead of planning");
  cmd->add_option("--l-hole-time", opts->l_hole_time,
                  "at most this many seconds to plan Fig. 6 (default: the scenario's limit; it "
                  "plans in about 10 s)")
      ->check(timeLimitRange());
  cmd->add_option("--width", opts->flags.width, "figure width (default 1280)")
      ->check(CLI::Range(16, 8192));
  cmd->add_option("--height", opts->flags.height, "figure height (default 720)")
      ->check(CLI::Range(16, 8192));
  cmd->add_option("--samples", opts->flags.samples, "MSAA samples (default 4)")
      ->check(CLI::IsMember({1, 2, 4, 8}));
  cmd->add_flag("--no-shadows", opts->flags.no_shadows, "no shadows");
  return [opts]() -> int { return runFigures(*opts); };
}

}  // namespace defvol::app
