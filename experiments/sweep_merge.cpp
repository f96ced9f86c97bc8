#include "experiments/sweep_merge.h"

#include <fmt/core.h>

#include <algorithm>
#include <filesystem>
#include <numeric>
#include <set>

#include "core/input_file.h"
#include "core/parse_number.h"
#include "core/wilson_interval.h"
#include "experiments/benchmark_log.h"
#include "experiments/sweep_folder.h"
#include "output/json_file.h"

namespace defvol {

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

/// The expansion sweep.json holds, enough to name every task without the manifest.
struct Plan {
  std::vector<std::string> scenarios;
  std::vector<std::string> settings;
  std::vector<std::uint64_t> seeds;
  long long tasks = 0;
};

Result<Plan> planOf(const json& j, const std::string& dir) {
  Plan p;
  try {
    p.scenarios = j["scenarios"].get<std::vector<std::string>>();
    for (const json& s : j["settings"])
      p.settings.push_back(s.at("name").get<std::string>());
    p.seeds = j["seeds"].get<std::vector<std::uint64_t>>();
    p.tasks = j["tasks"].get<long long>();
  } catch (const json::exception&) {
    p.tasks = -1;
  }
  const auto expected =
      static_cast<long long>(p.scenarios.size() * p.settings.size() * p.seeds.size());
  if (p.tasks < 1 || p.tasks != expected)
    return Error{dir +
                 "/sweep.json: its scenarios, settings and seeds do not make its task count; "
                 "remove the folder and run the sweep again"};
  return p;
}

/// One complete task's result, read back.
struct TaskResult {
  json task;
  OmplLog log;
};

Result<TaskResult> readTask(const std::string& dir, long long index, const Plan& plan) {
  const fs::path folder = sweepTaskFolder(dir, index);
  const std::string task_path = (folder / "task.json").string();
  Result<std::string> text = readInputFile(task_path, "task.json", 1u << 20);
  if (!text)
    return text.error();
  TaskResult r;
  r.task = json::parse(text.value(), nullptr, false);
  const auto seeds = static_cast<long long>(plan.seeds.size());
  const auto settings = static_cast<long long>(plan.settings.size());
  const std::string setting = plan.settings[static_cast<size_t>((index / seeds) % settings)];
  const std::uint64_t seed = plan.seeds[static_cast<size_t>(index % seeds)];
  if (r.task.is_discarded() || !r.task.is_object() || r.task.value("index", -1LL) != index ||
      r.task.value("setting", "") != setting || r.task.value("seed", 0ULL) != seed ||
      !r.task.contains("scenario") || !r.task["scenario"].is_string())
    return Error{task_path + ": not the result of task " + std::to_string(index) + " (setting '" +
                 setting + "', seed " + std::to_string(seed) + ") of this sweep"};
  Result<OmplLog> log = readOmplLog((folder / "run.log").string());
  if (!log)
    return log.error();
  if (log.value().planners.size() != 1 || log.value().planners[0].runs.size() != 1)
    return Error{(folder / "run.log").string() + ": expected one planner with one run"};
  r.log = std::move(log).value();
  return r;
}

/// A run's value in the column named `name`, or nullopt when it has none.
std::optional<double> runValue(const OmplLogPlanner& p, const std::string& name) {
  const int k = p.column(name);
  if (k < 0 || p.runs.front()[static_cast<size_t>(k)].empty())
    return std::nullopt;
  return parseNumber(p.runs.front()[static_cast<size_t>(k)]);
}

void addToCell(SweepCell& cell, const TaskResult& r) {
  const OmplLogPlanner& p = r.log.planners.front();
  ++cell.runs;
  cell.scenario = r.task["scenario"].get<std::string>();
  cell.time_limit = std::max(cell.time_limit, r.log.time_limit);
  cell.times.push_back(runValue(p, "time").value_or(r.log.time_limit));
  if (runValue(p, "solved").value_or(0.0) == 1.0) {
    ++cell.solved;
    if (const auto length = runValue(p, "path_length"))
      cell.lengths.push_back(*length);
  }
}

/// Adds a task's one run to its scenario's joined log: the experiment from its first task, a
/// planner per setting, runs in task order; hosts, start and total time gathered.
void addToLog(OmplLog& joined, const OmplLog& task, std::set<std::string>& hosts) {
  if (joined.planners.empty() && joined.experiment.empty()) {
    joined = task;
    joined.planners.clear();
    joined.total_seconds = 0.0;
    joined.runs_per_planner = 0;
  }
  hosts.insert(task.host);
  joined.started = std::min(joined.started, task.started);
  joined.seed = std::min(joined.seed, task.seed);
  joined.time_limit = std::max(joined.time_limit, task.time_limit);
  joined.total_seconds += task.total_seconds;
  const OmplLogPlanner& run = task.planners.front();
  auto planner = std::find_if(joined.planners.begin(), joined.planners.end(),
                              [&](const OmplLogPlanner& p) { return p.name == run.name; });
  if (planner == joined.planners.end()) {
    joined.planners.push_back(run);
    joined.planners.back().runs.clear();
    planner = joined.planners.end() - 1;
  }
  planner->runs.push_back(run.runs.front());
  joined.runs_per_planner =
      std::max(joined.runs_per_planner, static_cast<long long>(planner->runs.size()));
}

std::string failureReason(const std::string& dir, long long index) {
  Result<std::string> text = readInputFile(sweepFailureFile(dir, index), "failure note", 1u << 16);
  if (!text)
    return "";
  std::string reason = text.value();
  while (!reason.empty() && (reason.back() == '\n' || reason.back() == '\r'))
    reason.pop_back();
  return reason;
}

/// "NAME.log", or "K_NAME.log" when two scenarios of the sweep share a name.
std::vector<std::string> logNames(const std::vector<std::string>& names) {
  std::vector<std::string> files;
  for (size_t k = 0; k < names.size(); ++k) {
    const bool shared = std::count(names.begin(), names.end(), names[k]) > 1;
    files.push_back((shared ? std::to_string(k) + "_" : "") + names[k] + ".log");
  }
  return files;
}

/// "1.23", or ">=1.23" when the statistic includes an unsolved run's time (a lower bound).
std::string timeText(double t, bool bound) {
  return fmt::format("{}{:.2f}", bound ? ">=" : "", t);
}

struct CellStats {
  double rate = 0, lo = 0, hi = 1, median = 0, mean = 0, p95 = 0, length = 0;
  bool median_bound = false, mean_bound = false, p95_bound = false;
};

CellStats statsOf(const SweepCell& c) {
  CellStats s;
  if (c.runs == 0)
    return s;
  s.rate = static_cast<double>(c.solved) / static_cast<double>(c.runs);
  const RateInterval ci = wilsonInterval(c.solved, c.runs);
  s.lo = ci.lo;
  s.hi = ci.hi;
  s.median = quantile(c.times, 0.5);
  s.p95 = quantile(c.times, 0.95);
  s.mean = std::accumulate(c.times.begin(), c.times.end(), 0.0) / static_cast<double>(c.runs);
  s.median_bound = quantileIsLowerBound(c.runs, c.solved, 0.5);
  s.p95_bound = quantileIsLowerBound(c.runs, c.solved, 0.95);
  s.mean_bound = c.solved < c.runs;
  s.length = median(c.lengths);
  return s;
}

json summaryJson(const SweepMerge& m) {
  json cells = json::array();
  for (const SweepCell& c : m.cells) {
    const CellStats s = statsOf(c);
    json cell = {{"scenario", c.scenario},
                 {"scenario_file", c.scenario_file},
                 {"setting", c.setting},
                 {"expected", c.expected},
                 {"runs", c.runs},
                 {"solved", c.solved},
                 {"time_limit", c.time_limit}};
    if (c.runs > 0) {
      cell["success_rate"] = s.rate;
      cell["success_rate_95"] = {s.lo, s.hi};
      cell["time_median"] = s.median;
      cell["time_mean"] = s.mean;
      cell["time_p95"] = s.p95;
      cell["time_lower_bounds"] = {
          {"median", s.median_bound}, {"mean", s.mean_bound}, {"p95", s.p95_bound}};
    }
    if (c.solved > 0)
      cell["path_length_median"] = s.length;
    cells.push_back(cell);
  }
  json reasons = json::object();
  for (const auto& [index, why] : m.reasons)
    reasons[std::to_string(index)] = why;
  return {{"name", m.name},
          {"tasks", m.tasks},
          {"complete", m.tasks - static_cast<long long>(m.missing.size())},
          {"missing", m.missing},
          {"reasons", reasons},
          {"cells", cells}};
}

}  // namespace

Result<SweepMerge> mergeSweep(const std::string& dir) {
  Result<json> plan_json = readSweepPlan(dir);
  if (!plan_json)
    return plan_json.error();
  Result<Plan> plan = planOf(plan_json.value(), dir);
  if (!plan)
    return plan.error();
  const Plan& p = plan.value();
  SweepMerge m;
  m.name = plan_json.value().value("name", "");
  m.tasks = p.tasks;
  const size_t settings = p.settings.size(), seeds = p.seeds.size();
  for (const std::string& file : p.scenarios) {
    for (const std::string& setting : p.settings) {
      SweepCell cell;
      cell.scenario = fs::path(file).stem().string();
      cell.scenario_file = file;
      cell.setting = setting;
      cell.expected = static_cast<long long>(seeds);
      m.cells.push_back(cell);
    }
  }
  std::vector<OmplLog> logs(p.scenarios.size());
  std::vector<std::set<std::string>> hosts(p.scenarios.size());
  for (long long i = 0; i < p.tasks; ++i) {
    if (!sweepTaskComplete(dir, i)) {
      m.missing.push_back(i);
      if (std::string why = failureReason(dir, i); !why.empty())
        m.reasons[i] = "could not run: " + why;
      continue;
    }
    Result<TaskResult> r = readTask(dir, i, p);
    if (!r) {  // damaged by hand or by a disk: listed like a missing task, with what to do
      m.missing.push_back(i);
      m.reasons[i] = r.error().message + "; remove " + sweepTaskFolder(dir, i) +
                     " and run the sweep again to redo it";
      continue;
    }
    const size_t cell = static_cast<size_t>(i) / seeds;
    addToCell(m.cells[cell], r.value());
    addToLog(logs[cell / settings], r.value().log, hosts[cell / settings]);
  }
  std::vector<std::string> names;
  for (size_t k = 0; k < p.scenarios.size(); ++k)
    names.push_back(m.cells[k * settings].scenario);
  const std::vector<std::string> files = logNames(names);
  for (size_t k = 0; k < p.scenarios.size(); ++k) {
    if (logs[k].planners.empty())
      continue;
    std::string joined;
    for (const std::string& h : hosts[k])
      joined += (joined.empty() ? "" : ",") + h;  // one word: the statistics script keeps the last
    logs[k].host = joined;
    m.logs.emplace_back(files[k], std::move(logs[k]));
  }
  return m;
}

Status writeSweepMerge(const std::string& dir, const SweepMerge& m) {
  const fs::path merged = fs::path(dir) / "merged";
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(merged, ec)) {
    if (entry.path().extension() == ".log")
      fs::remove(entry.path(), ec);
  }
  for (const auto& [file, log] : m.logs) {
    if (auto ok = writeTextFile((merged / file).string(), omplLogText(log)); !ok)
      return ok;
  }
  if (auto ok = writeTextFile((merged / "summary.txt").string(), sweepSummaryTable(m)); !ok)
    return ok;
  return writeJsonFile((merged / "summary.json").string(), summaryJson(m));
}

std::string indexRanges(const std::vector<long long>& v) {
  std::string out;
  for (size_t k = 0; k < v.size();) {
    size_t e = k;
    while (e + 1 < v.size() && v[e + 1] == v[e] + 1)
      ++e;
    out +=
        (out.empty() ? "" : ",") + std::to_string(v[k]) + (e > k ? "-" + std::to_string(v[e]) : "");
    k = e + 1;
  }
  return out;
}

std::string sweepSummaryTable(const SweepMerge& m) {
  size_t sw = 8, tw = 7;
  for (const SweepCell& c : m.cells) {
    sw = std::max(sw, c.scenario.size());
    tw = std::max(tw, c.setting.size());
  }
  std::string out = fmt::format("{:<{}} {:<{}} {:>9} {:>6} {:>8} {:>15} {:>9} {:>9} {:>9} {:>8}\n",
                                "scenario", sw, "setting", tw, "runs", "solved", "success",
                                "95% interval", "median s", "mean s", "p95 s", "length");
  for (const SweepCell& c : m.cells) {
    const std::string runs = fmt::format("{}/{}", c.runs, c.expected);
    if (c.runs == 0) {
      out += fmt::format("{:<{}} {:<{}} {:>9} {:>6} {:>8} {:>15} {:>9} {:>9} {:>9} {:>8}\n",
                         c.scenario, sw, c.setting, tw, runs, "-", "-", "-", "-", "-", "-", "-");
      continue;
    }
    const CellStats s = statsOf(c);
    out +=
        fmt::format("{:<{}} {:<{}} {:>9} {:>6} {:>7.1f}% {:>15} {:>9} {:>9} {:>9} {:>8}\n",
                    c.scenario, sw, c.setting, tw, runs, c.solved, 100.0 * s.rate,
                    fmt::format("[{:.1f}, {:.1f}]%", 100.0 * s.lo, 100.0 * s.hi),
                    timeText(s.median, s.median_bound), timeText(s.mean, s.mean_bound),
                    timeText(s.p95, s.p95_bound), c.solved ? fmt::format("{:.4g}", s.length) : "-");
  }
  out +=
      "success: solved of the runs complete, with the 95% Wilson score interval; unsolved runs\n"
      "count at the time limit and '>=' marks times that are lower bounds; length: median of "
      "the solved paths\n";
  if (m.missing.empty()) {
    out += fmt::format("all {} tasks complete\n", m.tasks);
  } else {
    out += fmt::format("{} of {} tasks have no result: {}\n", m.missing.size(), m.tasks,
                       indexRanges(m.missing));
    for (const auto& [index, why] : m.reasons)
      out += fmt::format("  task {}: {}\n", index, why);
  }
  return out;
}

}  // namespace defvol
