#include "app/sweep_support.h"

#include <fmt/core.h>

#include <algorithm>
#include <charconv>
#include <cstdlib>
#include <filesystem>

#include "app/commands.h"
#include "experiments/sweep_merge.h"

namespace defvol::app {

Result<CheckedSweep> loadSweepChecked(const std::string& path) {
  Result<SweepManifest> m = loadSweepManifest(path);
  if (!m)
    return m.error();
  CheckedSweep checked;
  for (size_t k = 0; k < m.value().scenarios.size(); ++k) {
    Result<Scenario> sc = loadScenarioShowingProgress(m.value().scenarios[k]);
    const std::string where =
        m.value().scenario_where[k].str() + ": scenarios[" + std::to_string(k) + "]: ";
    if (!sc)
      return Error{where + "the scenario does not load: " + sc.error().message};
    if (sc.value().kind != Scenario::Kind::kPlan)
      return Error{where +
                   "a 'kind: shapes' scenario has nothing to plan; expected plan "
                   "scenarios"};
    // The planner keys of every setting against this scenario's (fractions that add up).
    for (size_t s = 0; s < m.value().settings.size(); ++s) {
      SweepTask task;
      task.scenario = static_cast<int>(k);
      task.setting = static_cast<int>(s);
      task.seed = m.value().seeds.front();
      if (Result<PlannerSettings> ok = sweepPlannerSettings(m.value(), task, sc.value().planner);
          !ok)
        return ok.error();
      else
        checked.longest_time_limit = std::max(checked.longest_time_limit, ok.value().time_limit);
    }
    checked.names.push_back(sc.value().name);
  }
  checked.manifest = std::move(m).value();
  return checked;
}

namespace {

/// A whole number from an environment variable, or nullopt when unset; an Error when set to
/// something else.
Result<std::optional<long long>> environmentIndex(const char* name) {
  const char* value = std::getenv(name);
  if (!value)
    return std::optional<long long>();
  const std::string text = value;
  long long n = -1;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), n);
  if (text.empty() || ec != std::errc() || end != text.data() + text.size() || n < 0)
    return Error{std::string(name) + " is '" + text + "', not a task index (a whole number)"};
  return std::optional<long long>(n);
}

}  // namespace

Result<long long> sweepTaskIndex(std::optional<long long> given, long long offset,
                                 long long count) {
  std::string source = "--index";
  if (!given) {
    for (const char* name : {"SLURM_ARRAY_TASK_ID", "JOB_COMPLETION_INDEX"}) {
      Result<std::optional<long long>> env = environmentIndex(name);
      if (!env)
        return env.error();
      if (env.value()) {
        given = *env.value() + offset;
        source = std::string(name) + (offset ? " + --index-offset" : "");
        break;
      }
    }
  }
  if (!given)
    return Error{
        "no task index: give --index I, or run it as a Slurm array task "
        "(SLURM_ARRAY_TASK_ID) or a Kubernetes Indexed Job pod (JOB_COMPLETION_INDEX)"};
  if (*given < 0 || *given >= count)
    return Error{source + " is " + std::to_string(*given) + ", but the sweep has tasks 0 to " +
                 std::to_string(count - 1) + " (defvol sweep list shows them)"};
  return *given;
}

int mergeAndPrint(const std::string& dir) {
  Result<SweepMerge> merge = mergeSweep(dir);
  if (!merge)
    return badInput(merge.error().message);
  if (auto ok = writeSweepMerge(dir, merge.value()); !ok)
    return badInput(ok.error().message);
  fmt::print("{}", sweepSummaryTable(merge.value()));
  const std::string merged = (std::filesystem::path(dir) / "merged").string();
  fmt::print(
      "wrote {} OMPL benchmark log(s), summary.txt and summary.json in {}\n"
      "  Planner Arena database: ompl_benchmark_statistics.py {}/*.log -d {}/sweep.db\n",
      merge.value().logs.size(), merged, merged, merged);
  return merge.value().missing.empty() ? 0 : 1;
}

}  // namespace defvol::app
