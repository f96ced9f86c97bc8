// `defvol sweep list | task | merge`: a sweep's numbered tasks, one task run alone, and the
// merge of their results (docs/sweeps.md). `sweep run`, `slurm` and `k8s` run the tasks.

#include <fmt/core.h>

#include <filesystem>
#include <nlohmann/json.hpp>

#include "app/commands.h"
#include "app/sweep_support.h"
#include "app/sweep_task.h"
#include "experiments/sweep_folder.h"

namespace defvol::app {

namespace {

struct SweepListOptions {
  std::string manifest;
  std::string out;  ///< "": no results to show
};

/// A task's state in DIR: complete with its status, failed, or not yet run.
std::string taskState(const std::string& dir, long long index) {
  if (sweepTaskComplete(dir, index)) {
    const nlohmann::json j = readTaskRecord(dir, index);  // null when unreadable
    return j.is_object() ? j.value("status", "complete") : "complete";
  }
  std::error_code ec;
  return std::filesystem::exists(sweepFailureFile(dir, index), ec) ? "failed" : "-";
}

int runSweepList(const SweepListOptions& o) {
  Result<CheckedSweep> checked = loadSweepChecked(o.manifest);
  if (!checked)
    return badInput(checked.error().message);
  const SweepManifest& m = checked.value().manifest;
  const std::vector<std::string>& names = checked.value().names;
  fmt::print("sweep {} ({}): {} scenario(s) x {} setting(s) x {} seed(s); time limit {}\n", m.name,
             m.path, m.scenarios.size(), m.settings.size(), m.seeds.size(),
             m.time_limit > 0.0 ? fmt::format("{:g} s", m.time_limit) : "each scenario's");
  size_t width = 8, setting_width = 7;
  for (const std::string& n : names)
    width = std::max(width, n.size());
  for (const SweepSetting& s : m.settings)
    setting_width = std::max(setting_width, s.name.size());
  fmt::print("{:>7}  {:<{}}  {:<{}}  {:>6}{}\n", "index", "scenario", width, "setting",
             setting_width, "seed", o.out.empty() ? "" : "  result");
  for (long long i = 0; i < m.taskCount(); ++i) {
    const SweepTask t = sweepTask(m, i);
    fmt::print("{:>7}  {:<{}}  {:<{}}  {:>6}{}\n", i, names[static_cast<size_t>(t.scenario)], width,
               m.settings[static_cast<size_t>(t.setting)].name, setting_width, t.seed,
               o.out.empty() ? "" : "  " + taskState(o.out, i));
  }
  fmt::print("{} tasks\n", m.taskCount());
  return 0;
}

struct SweepTaskOptions {
  std::string manifest;
  std::string out;
  std::optional<long long> index;
  long long index_offset = 0;
  int threads = 0;  ///< 0: the manifest's (default 1)
};

int runSweepTaskCommand(const SweepTaskOptions& o) {
  // The manifest alone: the task reads only its own scenario, so a thousand array tasks do not
  // each read every mesh of the sweep.
  Result<SweepManifest> m = loadSweepManifest(o.manifest);
  if (!m)
    return badInput(m.error().message);
  Result<long long> index = sweepTaskIndex(o.index, o.index_offset, m.value().taskCount());
  if (!index)
    return badInput(index.error().message);
  return runSweepTask(m.value(), index.value(), o.out, o.threads);
}

}  // namespace

Runner addSweepListCommand(CLI::App& sweep) {
  auto opts = std::make_shared<SweepListOptions>();
  CLI::App* cmd = sweep.add_subcommand(
      "list",
      "Print the sweep's tasks — index, scenario, setting, seed — and their count, after reading "
      "every scenario it lists. With --out DIR, also each task's result there.");
  cmd->add_option("manifest", opts->manifest, "the sweep manifest (YAML)")->required();
  cmd->add_option("--out", opts->out, "a sweep folder whose results to show");
  return [opts]() -> int { return runSweepList(*opts); };
}

Runner addSweepTaskCommand(CLI::App& sweep) {
  auto opts = std::make_shared<SweepTaskOptions>();
  CLI::App* cmd = sweep.add_subcommand(
      "task",
      "Run one task of the sweep and write DIR/tasks/I whole (task.json, report.json, run.log, "
      "path.json when solved); a task already complete is skipped. The index comes from --index, "
      "SLURM_ARRAY_TASK_ID or JOB_COMPLETION_INDEX. Exit 0 with a result, solved or not; 1 when "
      "the task could not run; 2 for bad input.");
  cmd->add_option("manifest", opts->manifest, "the sweep manifest (YAML)")->required();
  cmd->add_option("--out", opts->out, "the sweep folder")->required();
  cmd->add_option("--index", opts->index, "the task (default: from the scheduler's variable)")
      ->check(CLI::Range(0LL, kMaxSweepTasks - 1));
  cmd->add_option("--index-offset", opts->index_offset,
                  "added to SLURM_ARRAY_TASK_ID (a sweep larger than MaxArraySize is several "
                  "arrays)")
      ->check(CLI::Range(0LL, kMaxSweepTasks - 1));
  cmd->add_option("--threads", opts->threads,
                  "edge-checking threads (default: the manifest's threads, 1 unless set)")
      ->check(CLI::Range(1, 256));
  return [opts]() -> int { return runSweepTaskCommand(*opts); };
}

Runner addSweepMergeCommand(CLI::App& sweep) {
  auto dir = std::make_shared<std::string>();
  CLI::App* cmd = sweep.add_subcommand(
      "merge",
      "Join the results in DIR into one OMPL benchmark log per scenario (DIR/merged/NAME.log, "
      "each setting a planner) and print per scenario x setting the runs, solved, the success "
      "rate with its 95% Wilson interval, median, mean and 95th-percentile time and the median "
      "path length; tasks without a result are listed. Exit 0 when all are complete, 1 when "
      "some are missing.");
  cmd->add_option("dir", *dir, "the sweep folder")->required();
  return [dir]() -> int { return mergeAndPrint(*dir); };
}

}  // namespace defvol::app
