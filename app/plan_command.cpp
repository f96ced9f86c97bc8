// `defvol plan SCENARIO --out DIR`: a quasi-static path from the scenario's start to its goal.

#include <fmt/core.h>
#include <unistd.h>

#include <atomic>
#include <csignal>
#include <filesystem>

#include "app/commands.h"
#include "app/json_file.h"
#include "app/plan_output.h"
#include "app/scenario_loader.h"
#include "app/scenario_world.h"

namespace defvol::app {

namespace {

std::atomic<bool> g_interrupted{false};

extern "C" void onInterrupt(int) {
  g_interrupted.store(true);
}

struct PlanOptions {
  std::string scenario;
  std::string out;
  std::uint64_t seed = 0;   ///< 0: the scenario's
  double time_limit = 0.0;  ///< 0: the scenario's
};

int runPlan(const PlanOptions& o, CLI::App& cmd) {
  Result<Scenario> loaded = loadScenario(o.scenario);
  if (!loaded)
    return badInput(loaded.error().message);
  const Scenario& sc = loaded.value();
  if (sc.kind != Scenario::Kind::kPlan)
    return badInput(sc.path + ": a 'kind: shapes' scenario has nothing to plan (use check)");
  PlannerSettings settings = sc.planner;
  if (cmd.count("--seed"))
    settings.seed = o.seed;
  if (cmd.count("--time-limit"))
    settings.time_limit = o.time_limit;
  std::error_code ec;
  std::filesystem::create_directories(o.out, ec);
  if (ec)
    return badInput("--out: cannot create the folder " + o.out + ": " + ec.message());

  CollisionWorld world;
  addObstacles(sc, world);
  const bool terminal = isatty(fileno(stderr)) != 0;
  PlanCallbacks callbacks;
  callbacks.stop = &g_interrupted;
  callbacks.progress = [terminal](const PlanProgress& p) {
    if (!terminal)
      return;
    fmt::print(stderr,
               "\rnodes {:6}  edges {:7}  components {:5}  elapsed {:7.1f} s  goal distance "
               "{:8.4g}   ",
               p.nodes, p.edges, p.components, p.elapsed, p.closest);
    std::fflush(stderr);
  };
  g_interrupted.store(false);
  auto previous = std::signal(SIGINT, onInterrupt);
  const PlanResult result = plan(planningProblem(sc), world, settings, callbacks);
  std::signal(SIGINT, previous);
  if (terminal)
    fmt::print(stderr, "\n");

  const PlanReport& r = result.report;
  const std::string report_path = (std::filesystem::path(o.out) / "report.json").string();
  const std::string path_path = (std::filesystem::path(o.out) / "path.json").string();
  if (auto ok = writeJsonFile(report_path, reportJson(sc, settings, result)); !ok)
    return badInput(ok.error().message);
  if (r.status == PlanStatus::kSolved) {
    if (auto ok = writeJsonFile(path_path, pathJson(sc, settings, result)); !ok)
      return badInput(ok.error().message);
  } else {
    std::filesystem::remove(path_path, ec);  // no stale path from an earlier run
  }

  const auto& st = r.stats;
  fmt::print("{}: {} in {:.2f} s (seed {})\n", sc.name, toString(r.status), r.seconds,
             settings.seed);
  if (!r.message.empty())
    fmt::print("  {}\n", r.message);
  fmt::print(
      "  roadmap  {} nodes, {} edges, {} components; {} of {} deformations valid, {} of {} "
      "placements free\n",
      r.nodes, r.edges, r.components, st.deformations_valid, st.deformations_sampled,
      st.placements_free, st.placements_tried);
  if (st.corridor_length > 0.0)
    fmt::print(
        "  corridor {:.2f} m through the workspace ({:.2f} s); {} deformations laid along it, {} "
        "valid, {} free\n",
        st.corridor_length, st.corridor_seconds, st.deformations_laid, st.deformations_laid_valid,
        st.placements_laid_free);
  else if (st.corridor_seconds > 0.0)
    fmt::print("  corridor none found between start and goal ({:.2f} s)\n", st.corridor_seconds);
  fmt::print("  edges    {} tried, {} valid; rejected:", st.edges_tried, st.edges_valid);
  for (int k = 1; k < kRejectionCount; ++k) {
    if (st.edges_rejected[k])
      fmt::print(" {} {}", toString(static_cast<Rejection>(k)), st.edges_rejected[k]);
  }
  fmt::print("\n  time     minimization {:.2f} s, collision {:.2f} s, graph and other {:.2f} s\n",
             st.minimization_seconds, st.collision_seconds,
             std::max(0.0, r.seconds - st.minimization_seconds - st.collision_seconds));
  if (r.status == PlanStatus::kSolved) {
    fmt::print(
        "  path     {} waypoints ({} before smoothing), {} states, length {:.4g} ({:.4g} before), "
        "max energy {:.4g} J ({:.4g} before), min clearance {:.4g} m, largest step {:.3g} m\n",
        r.waypoints, r.waypoints_before_smoothing, result.path.size(), r.length,
        r.length_before_smoothing, r.max_energy, r.max_energy_before_smoothing, r.min_clearance,
        r.max_step);
    fmt::print("wrote {} and {}\n", path_path, report_path);
    return 0;
  }
  fmt::print("wrote {}\n", report_path);
  return 1;  // no path: none within the limit, an invalid start or goal, or interrupted
}

}  // namespace

Runner addPlanCommand(CLI::App& parent) {
  auto opts = std::make_shared<PlanOptions>();
  CLI::App* cmd = parent.add_subcommand(
      "plan",
      "Plan a quasi-static path from the scenario's start to its goal. Writes DIR/path.json and "
      "DIR/report.json. Exit 0 with a path, 1 with none within the time limit (or an invalid "
      "start or goal, or Ctrl-C), 2 for bad input.");
  cmd->add_option("scenario", opts->scenario, "the scenario file (YAML)")->required();
  cmd->add_option("--out", opts->out, "output folder")->required();
  cmd->add_option("--seed", opts->seed, "random seed, at least 1 (default: the scenario's)")
      ->check(CLI::Range(std::uint64_t{1}, std::numeric_limits<std::uint64_t>::max()));
  cmd->add_option("--time-limit", opts->time_limit, "seconds (default: the scenario's)")
      ->check(CLI::PositiveNumber);
  return [opts, cmd]() -> int { return runPlan(*opts, *cmd); };
}

}  // namespace defvol::app
