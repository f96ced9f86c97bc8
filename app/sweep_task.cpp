#include "app/sweep_task.h"

#include <fmt/core.h>

#include <cassert>
#include <filesystem>

#include "app/commands.h"
#include "app/plan_pipeline.h"
#include "core/host_name.h"
#include "core/stopwatch.h"
#include "experiments/benchmark_log.h"
#include "experiments/sweep_folder.h"
#include "output/json_file.h"
#include "planning/planner.h"

namespace defvol::app {

namespace {

namespace fs = std::filesystem;

/// The scenario as the setting plans it: with the setting's object model when it names one.
Result<Scenario> taskScenario(const SweepManifest& m, const SweepTask& task) {
  const std::string& file = m.scenarios[static_cast<size_t>(task.scenario)];
  Result<Scenario> loaded = loadScenarioShowingProgress(file);
  if (!loaded)
    return loaded.error();
  Scenario sc = std::move(loaded).value();
  if (sc.kind != Scenario::Kind::kPlan)
    return Error{file + ": a 'kind: shapes' scenario has nothing to plan; list plan scenarios"};
  const SweepSetting& setting = m.settings[static_cast<size_t>(task.setting)];
  const std::string model = setting.classic && setting.model.empty() ? "paper" : setting.model;
  if (!model.empty()) {
    [[maybe_unused]] const Status known = sc.problem.object.setModel(model);
    assert(known.ok());  // the manifest reader accepts only these names
  }
  return sc;
}

nlohmann::json taskJson(const SweepManifest& m, const SweepTask& task, const Scenario& sc,
                        const PlanReport& r, const std::string& started) {
  return {
      {"index", task.index},      {"scenario", sc.name},
      {"scenario_file", sc.path}, {"setting", m.settings[static_cast<size_t>(task.setting)].name},
      {"seed", task.seed},        {"status", toString(r.status)},
      {"seconds", r.seconds},     {"host", hostName()},
      {"started", started}};
}

/// Plans into the scratch folder and writes the run's files there; `interrupted` says a
/// Ctrl-C or SIGTERM (scancel) stopped the planner, which is no result but not a failure either.
Status planTask(const SweepManifest& m, const SweepTask& task, const Scenario& sc,
                const PlannerSettings& settings, const std::string& scratch, bool& interrupted) {
  const std::string started = utcTimestamp();
  const Stopwatch watch;
  const PlanRun run = planAndWrite(sc, settings, scratch);
  interrupted = run.result.report.status == PlanStatus::kInterrupted;
  if (interrupted)
    return Error{"interrupted; nothing of it kept (run it again to do it)"};
  if (run.exit_code == 2)
    return Error{"cannot write its results in " + scratch};
  const SweepSetting& setting = m.settings[static_cast<size_t>(task.setting)];
  BenchmarkVariant variant{"QuasiStaticPRM_" + setting.name, setting.name, settings, {}, ""};
  variant.runs.push_back({task.seed, run.result.report});
  const fs::path folder(scratch);
  if (auto ok =
          writeTextFile((folder / "run.log").string(),
                        benchmarkLog(sc, {variant}, settings.time_limit, watch.seconds(), started));
      !ok)
    return ok;
  // Last: a folder with task.json has everything (commitTask then makes it visible whole).
  return writeJsonFile((folder / "task.json").string(),
                       taskJson(m, task, sc, run.result.report, started));
}

}  // namespace

int runSweepTask(const SweepManifest& m, long long index, const std::string& out, int threads) {
  const SweepTask task = sweepTask(m, index);
  const std::string name = fmt::format("task {} of {}", index, m.taskCount());
  if (auto ok = claimSweepFolder(out, m); !ok)
    return badInput(ok.error().message);
  if (sweepTaskComplete(out, index)) {
    fmt::print("{}: already complete in {}; skipped\n", name, sweepTaskFolder(out, index));
    return 0;
  }
  const auto fail = [&](const std::string& why, bool record) {
    if (record)
      recordTaskFailure(out, index, why);
    fmt::print(stderr, "defvol: {}: {}\n", name, why);
    return 1;
  };
  Result<Scenario> sc = taskScenario(m, task);
  if (!sc)
    return fail(sc.error().message, true);
  Result<PlannerSettings> settings = sweepPlannerSettings(m, task, sc.value().planner);
  if (!settings)
    return fail(settings.error().message, true);
  if (threads > 0)
    settings.value().threads = threads;
  Result<std::string> scratch = newTaskScratch(out, index);
  if (!scratch)
    return fail(scratch.error().message, true);
  fmt::print("{}: {} setting {} seed {}\n", name, sc.value().path,
             m.settings[static_cast<size_t>(task.setting)].name, task.seed);
  std::fflush(stdout);
  bool interrupted = false;
  Status planned = planTask(m, task, sc.value(), settings.value(), scratch.value(), interrupted);
  if (planned)
    planned = commitTask(out, index, scratch.value());
  if (!planned) {
    std::error_code ec;
    fs::remove_all(scratch.value(), ec);
    return fail(planned.error().message, !interrupted);
  }
  fmt::print("{}: complete in {}\n", name, sweepTaskFolder(out, index));
  return 0;
}

}  // namespace defvol::app
