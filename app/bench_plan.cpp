// `defvol bench plan SCENARIO --runs R`: R seeds of the planner, an OMPL benchmark log (the
// format ompl_benchmark_statistics.py reads into a Planner Arena database), and a summary;
// with --compare-paper, the paper's unmodified scheme (its model, no warm start, no deformation
// cache, CG) on the same seeds in the same run, and the ratio of median times.

#include <fmt/core.h>

#include <algorithm>
#include <cstdio>

#include "app/commands.h"
#include "app/interrupt.h"
#include "core/stopwatch.h"
#include "experiments/benchmark_log.h"
#include "output/json_file.h"
#include "planning/planner_algorithms.h"
#include "scenario/scenario_loader.h"
#include "scenario/scenario_world.h"

namespace defvol::app {

namespace {

struct BenchPlanOptions {
  std::string scenario;
  int runs = 10;
  std::uint64_t first_seed = 1;
  double time_limit = 0.0;  ///< 0: the scenario's
  std::string log;
  bool compare_paper = false;
  bool compare_classic = false;
  std::vector<std::string> algorithms;  ///< empty: the scenario's
  std::vector<std::string> models;      ///< object models to compare; empty: the scenario's
  int threads = 0;                      ///< 0: every core (the classic and paper runs: 1)
};

double mean(const std::vector<double>& v) {
  double s = 0.0;
  for (double x : v)
    s += x;
  return v.empty() ? 0.0 : s / static_cast<double>(v.size());
}

void printSummary(const BenchmarkVariant& v, double limit) {
  std::vector<double> times, lengths, energies;
  int solved = 0;
  WorkCounts work;  // over every run: collision checks per second of checking, on any thread
  for (const BenchmarkRun& r : v.runs) {
    work += r.report.stats.work;
    times.push_back(runTime(r, limit));
    if (r.report.status == PlanStatus::kSolved) {
      ++solved;
      lengths.push_back(r.report.length);
      energies.push_back(r.report.max_energy);
    }
  }
  // Lengths and energies exist only for solved runs: a planner that solved nothing has none,
  // and a 0 there would read as a measurement.
  const std::string length = solved ? fmt::format("{:.4g}", median(lengths)) : "-";
  const std::string energy = solved ? fmt::format("{:.4g}", median(energies)) : "-";
  // With an unsolved run the times are lower bounds ('>=').
  const char* bound = solved < static_cast<int>(v.runs.size()) ? ">=" : "";
  const double per_check = work.secondsPerCollisionCheck();
  fmt::print("{:<14} {:>3}/{:<3} {:>10} {:>10} {:>14} {:>16} {:>10}\n", v.label, solved,
             v.runs.size(), fmt::format("{}{:.3f}", bound, median(times)),
             fmt::format("{}{:.3f}", bound, mean(times)), length, energy,
             per_check > 0.0 ? fmt::format("{:.0f}", 1.0 / per_check) : "-");
}

/// The planners to compare, in the order they run per seed: the scenario's (or each of
/// --algorithms), then the classic PRM and the paper's scheme when asked.
Result<std::vector<BenchmarkVariant>> variantsFor(const BenchPlanOptions& o,
                                                  const PlannerSettings& base) {
  std::vector<BenchmarkVariant> variants;
  if (!o.models.empty() && !o.algorithms.empty())
    return Error{"--models and --algorithms: compare one thing at a time"};
  for (const std::string& model : o.models) {
    if (LatticeSettings probe; !probe.setModel(model))
      return Error{"--models: unknown model '" + model + "'; expected springs, paper or fem"};
    variants.push_back({"QuasiStaticPRM_" + model, "defvol " + model, base, {}, model});
  }
  if (o.algorithms.empty() && o.models.empty())
    variants.push_back({"QuasiStaticPRM", "defvol", base, {}, ""});
  for (const std::string& name : o.algorithms) {
    const std::optional<PlannerAlgorithm> a = plannerAlgorithm(name);
    if (!a)
      return Error{"--algorithms: unknown planner '" + name + "'; expected one of " +
                   plannerAlgorithmNames()};
    PlannerSettings s = base;
    s.algorithm = *a;
    variants.push_back({std::string("defvol_") + name, std::string("defvol ") + name, s, {}, ""});
  }
  if (o.compare_classic)
    variants.push_back({"ClassicPRM", "classic PRM", classicSettings(base), {}, "paper"});
  if (o.compare_paper) {
    PlannerSettings paper = classicSettings(base);
    paper.solver = SolverKind::kConjugateGradient;
    paper.warm_start = false;
    paper.cache = false;
    variants.push_back({"PaperPRM", "paper scheme", paper, {}, "paper"});
  }
  return variants;
}

/// Every seed with every variant, interleaved, so that drifts in machine load hit all alike.
/// Ctrl-C (or SIGTERM) ends it after the seeds every variant finished: the seed under way is
/// dropped from all of them, so that each compares like with like. Returns false then.
bool planInterleaved(const Scenario& sc, const BenchPlanOptions& o,
                     std::vector<BenchmarkVariant>& variants) {
  const InterruptScope interrupt;
  for (int i = 0; i < o.runs; ++i) {
    const std::uint64_t seed = o.first_seed + static_cast<std::uint64_t>(i);
    for (BenchmarkVariant& v : variants) {
      const PlanResult r = planRun(sc, v, seed, &InterruptScope::flag());
      if (InterruptScope::raised()) {
        for (BenchmarkVariant& w : variants)
          if (!w.runs.empty() && w.runs.back().seed == seed)
            w.runs.pop_back();
        fmt::print("  seed {:<4} interrupted: kept the {} seed(s) before it\n", seed, i);
        return false;
      }
      fmt::print("  seed {:<4} {:<14} {:<12} {:8.3f} s  {:5} nodes\n", seed, v.label,
                 toString(r.report.status), r.report.seconds, r.report.nodes);
      std::fflush(stdout);
    }
  }
  return true;
}

/// Each other variant's median time against the first's, in the same run.
void printRatios(const std::vector<BenchmarkVariant>& variants, double limit) {
  const auto unsolved = [](const BenchmarkVariant& v) {
    return std::any_of(v.runs.begin(), v.runs.end(), [](const BenchmarkRun& r) {
      return r.report.status != PlanStatus::kSolved;
    });
  };
  const auto times = [limit](const BenchmarkVariant& v) {
    std::vector<double> t;
    for (const BenchmarkRun& r : v.runs)
      t.push_back(runTime(r, limit));
    return t;
  };
  const double first = median(times(variants[0]));
  for (size_t k = 1; k < variants.size(); ++k) {
    fmt::print("median time ratio {} / {}: {:.2f}x{}\n", variants[k].label, variants[0].label,
               median(times(variants[k])) / first,
               unsolved(variants[k]) || unsolved(variants[0])
                   ? " (unsolved runs count at the time limit)"
                   : "");
  }
}

int runBenchPlan(const BenchPlanOptions& o) {
  if (const Status seeds = benchSeedsFit(o.first_seed, o.runs); !seeds)
    return badInput(seeds.error().message);
  Result<Scenario> loaded = loadScenarioShowingProgress(o.scenario);
  if (!loaded)
    return badInput(loaded.error().message);
  const Scenario& sc = loaded.value();
  if (sc.kind != Scenario::Kind::kPlan)
    return badInput(sc.path + ": a 'kind: shapes' scenario has nothing to plan");
  PlannerSettings base = sc.planner;
  if (o.time_limit > 0.0)
    base.time_limit = o.time_limit;
  base.threads = threadCount(o.threads);
  const std::string log_path = o.log.empty() ? "out/bench_plan_" + sc.name + ".log" : o.log;
  Result<std::vector<BenchmarkVariant>> made = variantsFor(o, base);
  if (!made)
    return badInput(made.error().message);
  std::vector<BenchmarkVariant>& variants = made.value();

  const std::string started = utcTimestamp();
  const Stopwatch watch;
  fmt::print("bench plan {}: {} runs from seed {}, time limit {:g} s per run, {} thread(s)\n",
             sc.name, o.runs, o.first_seed, base.time_limit, base.threads);
  const bool complete = planInterleaved(sc, o, variants);
  if (variants.front().runs.empty()) {
    fmt::print(stderr, "defvol: interrupted before any seed was complete; no log written\n");
    return 1;
  }
  const double total = watch.seconds();
  fmt::print("{:<14} {:>7} {:>10} {:>10} {:>14} {:>16} {:>10}\n", "planner", "solved", "median s",
             "mean s", "median length", "median max E [J]", "checks/s");
  for (const BenchmarkVariant& v : variants)
    printSummary(v, base.time_limit);
  printRatios(variants, base.time_limit);
  if (auto ok =
          writeTextFile(log_path, benchmarkLog(sc, variants, base.time_limit, total, started));
      !ok)
    return badInput(ok.error().message);
  fmt::print("wrote {} (OMPL benchmark log: ompl_benchmark_statistics.py {} -d bench.db)\n",
             log_path, log_path);
  if (!complete) {
    fmt::print(stderr, "defvol: interrupted: the table and the log hold the {} complete seed(s)\n",
               variants.front().runs.size());
    return 1;
  }
  return 0;
}

}  // namespace

Runner addBenchPlanCommand(CLI::App& bench) {
  auto opts = std::make_shared<BenchPlanOptions>();
  CLI::App* cmd = bench.add_subcommand(
      "plan",
      "Plan a scenario with R seeds; write an OMPL benchmark log and print success rate, median "
      "and mean time, path length and largest energy along the path. --compare-paper also runs "
      "the paper's unmodified scheme (no warm start, no cache, CG) on the same seeds.");
  cmd->add_option("scenario", opts->scenario, "the scenario file (YAML)")->required();
  cmd->add_option("--runs", opts->runs, "number of seeds")
      ->capture_default_str()
      ->check(CLI::Range(1, 100000));
  cmd->add_option("--seed", opts->first_seed, "first seed (then +1 per run)")
      ->capture_default_str()
      ->check(seedRange());
  cmd->add_option("--time-limit", opts->time_limit, "seconds per run (default: the scenario's)")
      ->check(timeLimitRange());
  cmd->add_option("--log", opts->log, "benchmark log file (default out/bench_plan_NAME.log)");
  cmd->add_flag("--compare-classic", opts->compare_classic,
                "also run the classic PRM: the planner before rigid edges, end shapes, several "
                "corridors and face B's corridor (K nearest only, edges within components)");
  cmd->add_option("--algorithms", opts->algorithms,
                  "plan with each of these (" + plannerAlgorithmNames() +
                      ") instead of the "
                      "scenario's, interleaved")
      ->delimiter(',');
  cmd->add_option("--models", opts->models,
                  "plan with each of these object models (springs, paper, fem; fem with the "
                  "scenario's law) instead of the scenario's, interleaved")
      ->delimiter(',');
  cmd->add_flag("--compare-paper", opts->compare_paper,
                "also run the paper's scheme: its model (angular springs, Eq. 11), no warm start, "
                "no cache, CG");
  addThreadsOption(*cmd, opts->threads);
  return [opts]() -> int { return runBenchPlan(*opts); };
}

}  // namespace defvol::app
