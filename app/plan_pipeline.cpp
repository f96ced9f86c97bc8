#include "app/plan_pipeline.h"

#include <fmt/core.h>
#include <unistd.h>

#include <atomic>
#include <filesystem>

#include "app/commands.h"
#include "app/interrupt.h"
#include "output/json_file.h"
#include "output/path_file.h"
#include "output/report_file.h"
#include "scenario/scenario_world.h"

namespace defvol::app {

namespace {

/// Why there is no corridor, in words, from CorridorOutcome's name.
std::string corridorWhy(const std::string& outcome) {
  if (outcome == "blocked_end")
    return "the start or the goal has no room for the pipe's section around its centroid";
  if (outcome == "no_passage")
    return "the free workspace does not join the start to the goal (searched all of it)";
  if (outcome == "cell_budget")
    return "the search expanded its cell budget before reaching the goal";
  if (outcome == "stopped")
    return "the search ran out of time";
  return outcome;
}

}  // namespace

namespace {

/// Plans with a progress line on a terminal's stderr; Ctrl-C stops the planner cleanly.
PlanResult planWithProgress(const Scenario& sc, const PlannerSettings& settings) {
  const bool terminal = isatty(fileno(stderr)) != 0;
  PlanCallbacks callbacks;
  const InterruptScope interrupt;
  callbacks.stop = &InterruptScope::flag();
  callbacks.progress = [terminal](const PlanProgress& p) {
    if (!terminal)
      return;
    fmt::print(stderr,
               "\rnodes {:6}  edges {:7}  components {:5}  elapsed {:7.1f} s  goal distance "
               "{:8.4g}   ",
               p.nodes, p.edges, p.components, p.elapsed, p.closest);
    std::fflush(stderr);
  };
  PlanResult result = planScenario(sc, settings, callbacks);
  if (terminal)
    fmt::print(stderr, "\n");
  return result;
}

/// The summary on stdout: status, roadmap, corridor, edges, times, threads.
void printSummary(const Scenario& sc, const PlannerSettings& settings, const PlanReport& r) {
  const auto& st = r.stats;
  fmt::print("{}: {} in {:.2f} s (seed {})\n", sc.name, toString(r.status), r.seconds,
             settings.seed);
  if (!r.message.empty())
    fmt::print("  {}\n", r.message);
  fmt::print(
      "  roadmap  {} nodes, {} edges, {} components; {} of {} deformations valid, {} of {} "
      "placements free\n",
      r.nodes, r.edges, r.components, st.sampling.deformations_valid,
      st.sampling.deformations_sampled, st.sampling.placements_free, st.sampling.placements_tried);
  if (st.corridor.length > 0.0)
    fmt::print(
        "  corridor {} route(s), the first {:.2f} m ({:.2f} s, {} cells measured); {} deformations "
        "laid along them, {} valid, {} free; {} end shapes re-placed\n",
        st.corridor.routes, st.corridor.length, st.corridor.seconds, st.corridor.measured,
        st.sampling.deformations_laid, st.sampling.deformations_laid_valid,
        st.sampling.placements_laid_free, st.sampling.end_shapes_placed);
  else if (!st.corridor.outcome.empty())
    fmt::print("  corridor none: {} ({} cells searched, {:.2f} s)\n",
               corridorWhy(st.corridor.outcome), st.corridor.cells, st.corridor.seconds);
  if (st.passages.threaded > 0)
    fmt::print(
        "  passages {} rows along face B's threading route; {} of {} states free ({} of {} "
        "steered round an obstacle), in {} chains\n",
        st.passages.threaded, st.passages.states_free, st.passages.states, st.passages.steered_free,
        st.passages.steered, st.passages.runs);
  else if (st.passages.proposed > 0)
    fmt::print(
        "  passages {} proposed ({} along tracks, {} rigid arcs valid); {} of {} states "
        "free ({} of {} fitted to their track), in {} chains\n",
        st.passages.proposed, st.passages.tracks, st.passages.arcs_valid, st.passages.states_free,
        st.passages.states, st.passages.fitted_free, st.passages.fitted, st.passages.runs);
  fmt::print("  edges    {} tried, {} valid; rejected:", st.edges.tried, st.edges.valid);
  for (int k = 1; k < kFaultCount; ++k) {
    if (st.edges.rejected[k])
      fmt::print(" {} {}", toString(static_cast<Fault>(k)), st.edges.rejected[k]);
  }
  if (st.edges.cached > 0 || st.edges.retried > 0)
    fmt::print("; {} answered from an earlier rejection, {} checked again after one",
               st.edges.cached, st.edges.retried);
  const PhaseTimes& p = r.phases;
  fmt::print(
      "\n  time     start and goal {:.2f} s, set-up {:.2f} s, search {:.2f} s, smoothing {:.2f} s, "
      "dense path {:.2f} s\n",
      p.start_and_goal, p.setup, p.search, p.smoothing, p.dense_path);
  fmt::print(
      "  work     minimization {:.2f} s, collision {:.2f} s ({} checks, {:.0f} per second){}\n",
      st.work.minimization_seconds, st.work.collision_seconds, st.work.collision_checks,
      st.work.collision_seconds > 0.0 ? st.work.collision_checks / st.work.collision_seconds : 0.0,
      st.parallel.threads > 1 ? ", summed over the threads" : "");
  if (st.parallel.threads > 1 && st.parallel.seconds > 0.0)
    fmt::print(
        "  threads  {}: {:.2f} s in parallel loops, workers busy {:.0f} % of it\n",
        st.parallel.threads, st.parallel.seconds,
        100.0 * st.parallel.worker_busy_seconds / (st.parallel.threads * st.parallel.seconds));
}

}  // namespace

PlanRun planAndWrite(const Scenario& sc, const PlannerSettings& settings, const std::string& out) {
  PlanRun run;
  std::error_code ec;
  run.result = planWithProgress(sc, settings);
  const PlanResult& result = run.result;
  const PlanReport& r = result.report;
  const std::string report_path = (std::filesystem::path(out) / "report.json").string();
  const std::string path_path = (std::filesystem::path(out) / "path.json").string();
  // The path first, then the report that says it was written: a write that fails (a full
  // disk) leaves neither, never a report saying "solved" beside no path. Nothing stale either:
  // an earlier run's files go when this run's cannot be written.
  if (r.status == PlanStatus::kSolved) {
    if (auto ok = writePathFile(path_path, sc, settings, result); !ok) {
      std::filesystem::remove(report_path, ec);
      run.exit_code = badInput(ok.error().message);
      return run;
    }
  } else {
    std::filesystem::remove(path_path, ec);
  }
  if (auto ok = writeJsonFile(report_path, reportJson(sc, settings, result)); !ok) {
    std::filesystem::remove(path_path, ec);
    run.exit_code = badInput(ok.error().message);
    return run;
  }
  printSummary(sc, settings, r);
  if (r.status == PlanStatus::kSolved) {
    fmt::print(
        "  path     {} waypoints ({} before smoothing), {} states, length {:.4g} ({:.4g} before), "
        "max energy {:.4g} J ({:.4g} before)\n"
        "  clearance {:.4g} m at the states, at least {:.4g} m between them; largest step {:.3g} m "
        "(bound {:.3g} m)\n",
        r.waypoints, r.waypoints_before_smoothing, result.path.size(), r.length,
        r.length_before_smoothing, r.max_energy, r.max_energy_before_smoothing, r.min_clearance,
        r.min_clearance_between, r.max_step, r.step_bound);
    fmt::print("wrote {} and {}\n", path_path, report_path);
    run.exit_code = 0;
    return run;
  }
  fmt::print("wrote {}\n", report_path);
  run.exit_code = 1;  // no path: none within the limit, an invalid start or goal, or interrupted
  return run;
}

}  // namespace defvol::app
