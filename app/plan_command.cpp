// `defvol plan SCENARIO --out DIR`: a quasi-static path from the scenario's start to its goal.

#include <filesystem>

#include "app/commands.h"
#include "app/plan_pipeline.h"
#include "planning/planner_algorithms.h"
#include "scenario/scenario_loader.h"

namespace defvol::app {

namespace {

struct PlanOptions {
  std::string scenario;
  std::string out;
  std::uint64_t seed = 0;   ///< 0: the scenario's
  double time_limit = 0.0;  ///< 0: the scenario's
  std::string algorithm;    ///< "": the scenario's
  int threads = 0;          ///< 0: every core
};

int runPlan(const PlanOptions& o, const CLI::App& cmd) {
  Result<Scenario> loaded = loadScenarioShowingProgress(o.scenario);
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
  settings.threads = threadCount(o.threads);
  if (cmd.count("--algorithm")) {
    const std::optional<PlannerAlgorithm> a = plannerAlgorithm(o.algorithm);
    if (!a)
      return badInput("--algorithm: unknown planner '" + o.algorithm + "'; expected one of " +
                      plannerAlgorithmNames());
    settings.algorithm = *a;
  }
  std::error_code ec;
  std::filesystem::create_directories(o.out, ec);
  if (ec)
    return badInput("--out: cannot create the folder " + o.out + ": " + ec.message());

  return planAndWrite(sc, settings, o.out).exit_code;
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
      ->check(seedRange());
  cmd->add_option("--time-limit", opts->time_limit, "seconds (default: the scenario's)")
      ->check(timeLimitRange());
  cmd->add_option("--algorithm", opts->algorithm,
                  "the search: " + plannerAlgorithmNames() + " (default: the scenario's)");
  addThreadsOption(*cmd, opts->threads);
  return [opts, cmd]() -> int { return runPlan(*opts, *cmd); };
}

}  // namespace defvol::app
