// `defvol bench suite [--dir DIR] [--runs R]`: every scenario of a folder (the shipped
// scenarios/suite by default) planned with R seeds, one OMPL benchmark log per scenario, and one
// table row per scenario: how many runs solved, how many of their paths held up when re-checked
// from scratch (path_recheck.h), the time's median, 95th percentile and worst, and the median
// path length.

#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "app/commands.h"
#include "app/interrupt.h"
#include "app/render_options.h"
#include "core/stopwatch.h"
#include "experiments/benchmark_log.h"
#include "output/json_file.h"
#include "planning/path_recheck.h"
#include "scenario/scenario_loader.h"
#include "scenario/scenario_world.h"

namespace defvol::app {

namespace {

namespace fs = std::filesystem;

struct BenchSuiteOptions {
  std::string dir;  ///< empty: the shipped scenarios/suite
  int runs = 3;
  std::uint64_t first_seed = 1;
  double time_limit = 0.0;  ///< 0: each scenario's
  std::string log_dir = "out/bench_suite";
  bool classic = false;  ///< the classic PRM and the paper's model (classicSettings)
  int threads = 0;       ///< 0: every core (--classic: 1)
  std::string model;     ///< empty: each scenario's own
};

/// The q-quantile of the run times, and whether it is only a lower bound: unsolved runs count at
/// the time limit and sort last, so the quantile is exact only when the order statistics it
/// interpolates between are all solved runs.
std::string timeCell(const std::vector<double>& times, int solved, double q) {
  const bool bound = quantileIsLowerBound(static_cast<long long>(times.size()), solved, q);
  return fmt::format("{}{:.2f}", bound ? ">=" : "", quantile(times, q));
}

struct Row {
  std::string name;
  int solved = 0, runs = 0, held_up = 0;
  std::string median, p95, worst, length;
};

Row summarize(const std::string& name, const BenchmarkVariant& v, double limit, int held_up) {
  Row row;
  row.name = name;
  row.held_up = held_up;
  row.runs = static_cast<int>(v.runs.size());
  std::vector<double> times, lengths;
  for (const BenchmarkRun& r : v.runs) {
    times.push_back(runTime(r, limit));
    if (r.report.status == PlanStatus::kSolved) {
      ++row.solved;
      lengths.push_back(r.report.length);
    }
  }
  row.median = timeCell(times, row.solved, 0.5);
  row.p95 = timeCell(times, row.solved, 0.95);
  row.worst = timeCell(times, row.solved, 1.0);
  // No solved run, no path: nothing to measure, and a 0 would read as a measurement.
  row.length = row.solved ? fmt::format("{:.4g}", median(lengths)) : "-";
  return row;
}

/// The scenario files of the folder (the shipped suite by default), every one read before any
/// planning, so that a typo in the last one does not cost the hours spent on the others.
///   dir  the folder, or "" for the shipped suite (then set to it)
Result<std::vector<Scenario>> loadSuite(std::string& dir) {
  if (dir.empty()) {
    const std::string shipped = shippedScenarioDir();
    if (shipped.empty())
      return Error{"no shipped scenarios/suite found; give one with --dir DIR"};
    dir = (fs::path(shipped) / "suite").string();
  }
  std::error_code ec;
  if (!fs::is_directory(dir, ec))
    return Error{"--dir " + dir + " is not a folder; expected a folder of scenario files"};
  std::vector<std::string> files;
  for (const auto& entry : fs::directory_iterator(dir, ec)) {
    const std::string ext = entry.path().extension().string();
    if (entry.is_regular_file() && (ext == ".yaml" || ext == ".yml"))
      files.push_back(entry.path().string());
  }
  std::sort(files.begin(), files.end());
  std::vector<Scenario> scenarios;
  for (const std::string& file : files) {
    Result<Scenario> loaded = loadScenarioShowingProgress(file);
    if (!loaded)
      return loaded.error();
    if (loaded.value().kind != Scenario::Kind::kPlan) {
      fmt::print("skipping {}: a 'kind: shapes' scenario has nothing to plan\n", file);
      continue;
    }
    scenarios.push_back(std::move(loaded).value());
  }
  if (scenarios.empty())
    return Error{dir + " holds no plan scenarios (*.yaml)"};
  return scenarios;
}

/// "  holds up", or the re-check's first problem; and its marginal states.
std::string recheckNote(const PathRecheck& again) {
  std::string note = again.holdsUp() ? "  holds up"
                                     : fmt::format("  {} problem(s) re-checked: {}",
                                                   again.problems.size(), again.problems.front());
  if (!again.marginal.empty())
    note += fmt::format("; {} marginal state(s), the first: {}", again.marginal.size(),
                        again.marginal.front());
  return note;
}

/// One scenario with the variant's settings over the seeds, each solved path re-checked from
/// scratch; one line per run. Returns how many paths held up. Stops at Ctrl-C (or SIGTERM),
/// keeping the runs before it.
int planSeeds(const Scenario& sc, BenchmarkVariant& v, const BenchSuiteOptions& o) {
  int held_up = 0;
  for (int i = 0; i < o.runs; ++i) {
    const std::uint64_t seed = o.first_seed + static_cast<std::uint64_t>(i);
    const PlanResult r = planRun(sc, v, seed, &InterruptScope::flag());
    if (InterruptScope::raised()) {
      fmt::print("  {:<24} seed {:<4} interrupted\n", sc.name, seed);
      break;
    }
    std::string recheck;
    if (r.report.status == PlanStatus::kSolved) {
      CollisionWorld fresh;
      addObstacles(sc, fresh);
      const PathRecheck again =
          recheckPath(variantProblem(sc, v), fresh, r.report.step_bound, r.path);
      held_up += again.holdsUp();
      recheck = recheckNote(again);
    }
    fmt::print("  {:<24} seed {:<4} {:<12} {:8.2f} s  {:6} nodes{}\n", sc.name, seed,
               toString(r.report.status), r.report.seconds, r.report.nodes, recheck);
    std::fflush(stdout);
  }
  return held_up;
}

void printTable(const std::vector<Row>& rows) {
  size_t width = 8;
  for (const Row& r : rows)
    width = std::max(width, r.name.size());
  fmt::print("{:<{}} {:>7} {:>8} {:>10} {:>10} {:>10} {:>14}\n", "scenario", width, "solved",
             "held up", "median s", "p95 s", "worst s", "median length");
  for (const Row& r : rows) {
    fmt::print("{:<{}} {:>7} {:>8} {:>10} {:>10} {:>10} {:>14}\n", r.name, width,
               fmt::format("{}/{}", r.solved, r.runs), fmt::format("{}/{}", r.held_up, r.solved),
               r.median, r.p95, r.worst, r.length);
  }
  fmt::print(
      "unsolved runs count at the time limit; '>=' marks times that are lower bounds;\n"
      "held up: solved paths that pass every check again from scratch (path_recheck.h)\n");
}

int runBenchSuite(const BenchSuiteOptions& o) {
  if (const Status seeds = benchSeedsFit(o.first_seed, o.runs); !seeds)
    return badInput(seeds.error().message);
  std::string dir = o.dir;
  Result<std::vector<Scenario>> suite = loadSuite(dir);
  if (!suite)
    return badInput(suite.error().message);
  const std::vector<Scenario>& scenarios = suite.value();
  fmt::print("bench suite {}: {} scenarios, {} runs each from seed {}, time limit per run: {}{}\n",
             dir, scenarios.size(), o.runs, o.first_seed,
             o.time_limit > 0.0 ? fmt::format("{:g} s", o.time_limit) : "each scenario's",
             o.model.empty() ? "" : ", model " + o.model);
  std::vector<Row> rows;
  std::vector<std::string> logs;
  const InterruptScope interrupt;
  for (const Scenario& sc : scenarios) {
    BenchmarkVariant v{"QuasiStaticPRM", "defvol", sc.planner, {}, ""};
    v.settings.threads = threadCount(o.threads);
    if (o.classic)
      v = {"ClassicPRM", "classic PRM", classicSettings(sc.planner), {}, "paper"};
    if (!o.model.empty())
      v.model = o.model;
    if (o.time_limit > 0.0)
      v.settings.time_limit = o.time_limit;
    const double limit = v.settings.time_limit;
    const std::string started = utcTimestamp();
    const Stopwatch watch;
    const int held_up = planSeeds(sc, v, o);
    if (v.runs.empty())
      break;  // interrupted in its first run
    const std::string log = (fs::path(o.log_dir) / (sc.name + ".log")).string();
    if (auto ok = writeTextFile(log, benchmarkLog(sc, {v}, limit, watch.seconds(), started)); !ok)
      return badInput(ok.error().message);
    logs.push_back(log);
    rows.push_back(summarize(sc.name, v, limit, held_up));
    if (InterruptScope::raised())
      break;
  }
  if (rows.empty()) {
    fmt::print(stderr, "defvol: interrupted before any run was complete; no log written\n");
    return 1;
  }
  printTable(rows);
  fmt::print("wrote {} OMPL benchmark logs in {} (ompl_benchmark_statistics.py LOG -d bench.db)\n",
             logs.size(), o.log_dir);
  if (InterruptScope::raised()) {
    fmt::print(stderr,
               "defvol: interrupted: the table and the logs hold the runs complete before it\n");
    return 1;
  }
  return 0;
}

}  // namespace

Runner addBenchSuiteCommand(CLI::App& bench) {
  auto opts = std::make_shared<BenchSuiteOptions>();
  CLI::App* cmd = bench.add_subcommand(
      "suite",
      "Plan every scenario of a folder (default: the shipped scenarios/suite) with R seeds; write "
      "one OMPL benchmark log per scenario and print per scenario the runs solved, the median, "
      "95th percentile and worst time (unsolved runs at the time limit) and the median path "
      "length.");
  cmd->add_option("--dir", opts->dir, "folder of scenario files (default: scenarios/suite)");
  cmd->add_option("--runs", opts->runs, "seeds per scenario")
      ->capture_default_str()
      ->check(CLI::Range(1, 100000));
  cmd->add_option("--seed", opts->first_seed, "first seed (then +1 per run)")
      ->capture_default_str()
      ->check(seedRange());
  cmd->add_option("--time-limit", opts->time_limit, "seconds per run (default: each scenario's)")
      ->check(timeLimitRange());
  cmd->add_option("--model", opts->model,
                  "plan every scenario with this object model instead of its own: springs, "
                  "paper or fem (fem with each scenario's law)")
      ->check(CLI::IsMember({"springs", "paper", "fem"}));
  cmd->add_flag("--classic", opts->classic,
                "plan with the classic PRM and the paper's spring model instead (the planner "
                "before the suite: bench plan --compare-classic)");
  cmd->add_option("--log-dir", opts->log_dir, "folder for the benchmark logs, one NAME.log each")
      ->capture_default_str();
  addThreadsOption(*cmd, opts->threads);
  return [opts]() -> int { return runBenchSuite(*opts); };
}

}  // namespace defvol::app
