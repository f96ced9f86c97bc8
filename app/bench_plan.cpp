// `defvol bench plan SCENARIO --runs R`: R seeds of the planner, an OMPL benchmark log (the
// format ompl_benchmark_statistics.py reads into a Planner Arena database), and a summary;
// with --compare-paper, the paper's unmodified scheme (no warm start, no deformation cache, CG)
// on the same seeds in the same run, and the ratio of median times.

#include <fmt/core.h>
#include <ompl/base/PlannerStatus.h>
#include <ompl/config.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <ctime>
#include <filesystem>
#include <map>
#include <sstream>

#include "app/commands.h"
#include "app/json_file.h"
#include "app/plan_output.h"
#include "app/scenario_loader.h"
#include "app/scenario_world.h"

namespace defvol::app {

namespace {

struct BenchPlanOptions {
  std::string scenario;
  int runs = 10;
  std::uint64_t first_seed = 1;
  double time_limit = 0.0;  ///< 0: the scenario's
  std::string log;
  bool compare_paper = false;
};

struct Run {
  std::uint64_t seed = 0;
  PlanReport report;
};

struct Variant {
  std::string name;  ///< in the log: geometric_<name>
  std::string label;
  PlannerSettings settings;
  std::vector<Run> runs;
};

double median(std::vector<double> v) {
  if (v.empty())
    return 0.0;
  std::sort(v.begin(), v.end());
  return v.size() % 2 ? v[v.size() / 2] : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]);
}

double mean(const std::vector<double>& v) {
  double s = 0.0;
  for (double x : v)
    s += x;
  return v.empty() ? 0.0 : s / static_cast<double>(v.size());
}

/// A run's time, counting an unsolved run at the time limit (so medians are lower bounds).
double runTime(const Run& r, double limit) {
  return r.report.status == PlanStatus::kSolved ? r.report.seconds
                                                : std::max(limit, r.report.seconds);
}

int statusEnum(PlanStatus s) {
  using ompl::base::PlannerStatus;
  switch (s) {
    case PlanStatus::kSolved:
      return PlannerStatus::EXACT_SOLUTION;
    case PlanStatus::kNoPath:
      return PlannerStatus::TIMEOUT;
    case PlanStatus::kInterrupted:
      return PlannerStatus::ABORT;
    case PlanStatus::kInvalidStart:
      return PlannerStatus::INVALID_START;
    case PlanStatus::kInvalidGoal:
      return PlannerStatus::INVALID_GOAL;
    case PlanStatus::kFailedCheck:
      return PlannerStatus::CRASH;
  }
  return PlannerStatus::UNKNOWN;
}

std::string hostName() {
  char name[256] = {};
  return gethostname(name, sizeof name - 1) == 0 ? name : "unknown";
}

/// OMPL's benchmark log, as ompl::tools::Benchmark::saveResultsToStream writes it.
std::string benchmarkLog(const Scenario& sc, const std::vector<Variant>& variants, double limit,
                         double total_seconds, const std::string& started) {
  std::ostringstream out;
  // Debian's config.h leaves OMPL_VERSION empty; the numbers are set.
  out << "OMPL version " << OMPL_MAJOR_VERSION << "." << OMPL_MINOR_VERSION << "."
      << OMPL_PATCH_VERSION << "\n";
  out << "Experiment defvol_" << sc.name << "\n";
  out << "0 experiment properties\n";
  out << "Running on " << hostName() << "\n";
  out << "Starting at " << started << "\n";
  out << "<<<|\nscenario " << sc.path << "\nlattice " << sc.object.dims[0] << "x"
      << sc.object.dims[1] << "x" << sc.object.dims[2] << "\n|>>>\n";
  out << "<<<|\n|>>>\n";
  out << variants.front().runs.front().seed << " is the random seed\n";
  out << limit << " seconds per run\n";
  out << "0 MB per run\n";
  out << variants.front().runs.size() << " runs per planner\n";
  out << total_seconds << " seconds spent to collect the data\n";
  out << "1 enum type\nstatus";
  for (int i = 0; i < ompl::base::PlannerStatus::TYPE_COUNT; ++i) {
    out << '|'
        << ompl::base::PlannerStatus(static_cast<ompl::base::PlannerStatus::StatusType>(i))
               .asString();
  }
  out << "\n" << variants.size() << " planners\n";
  for (const Variant& v : variants) {
    out << "geometric_" << v.name << "\n";
    const PlannerSettings& s = v.settings;
    const std::map<std::string, std::string> common = {
        {"cache", s.cache ? "1" : "0"},
        {"enhancement_nodes", std::to_string(s.enhancement_nodes)},
        {"neighbours", std::to_string(s.neighbours)},
        {"nodes_per_deformation", std::to_string(s.nodes_per_deformation)},
        {"resolution", fmt::format("{}", s.resolution)},
        {"solver", toString(s.solver)},
        {"warm_start", s.warm_start ? "1" : "0"}};
    out << common.size() << " common properties\n";
    for (const auto& [k, value] : common)
      out << k << " = " << value << "\n";
    // Sorted by name, as OMPL sorts them.
    const std::vector<std::string> properties = {
        "collision_time REAL",  "edges_tried INTEGER", "graph_motions INTEGER",
        "graph_states INTEGER", "max_energy REAL",     "minimization_time REAL",
        "path_length REAL",     "seed INTEGER",        "simplification_time REAL",
        "solved BOOLEAN",       "status ENUM",         "time REAL"};
    out << properties.size() << " properties for each run\n";
    for (const auto& p : properties)
      out << p << "\n";
    out << v.runs.size() << " runs\n";
    for (const Run& run : v.runs) {
      const PlanReport& r = run.report;
      const bool solved = r.status == PlanStatus::kSolved;
      out << r.stats.collision_seconds << "; " << r.stats.edges_tried << "; " << r.edges << "; "
          << r.nodes << "; " << (solved ? fmt::format("{}", r.max_energy) : "") << "; "
          << r.stats.minimization_seconds << "; " << (solved ? fmt::format("{}", r.length) : "")
          << "; " << run.seed << "; " << r.smoothing_seconds << "; " << (solved ? 1 : 0) << "; "
          << statusEnum(r.status) << "; " << runTime(run, limit) << "; \n";
    }
    out << ".\n";
  }
  return out.str();
}

void printSummary(const Variant& v, double limit) {
  std::vector<double> times, lengths, energies;
  int solved = 0;
  for (const Run& r : v.runs) {
    times.push_back(runTime(r, limit));
    if (r.report.status == PlanStatus::kSolved) {
      ++solved;
      lengths.push_back(r.report.length);
      energies.push_back(r.report.max_energy);
    }
  }
  fmt::print("{:<14} {:>3}/{:<3} {:>10.3f} {:>10.3f} {:>14.4g} {:>16.4g}\n", v.label, solved,
             v.runs.size(), median(times), mean(times), median(lengths), median(energies));
}

int runBenchPlan(const BenchPlanOptions& o) {
  Result<Scenario> loaded = loadScenario(o.scenario);
  if (!loaded)
    return badInput(loaded.error().message);
  const Scenario& sc = loaded.value();
  if (sc.kind != Scenario::Kind::kPlan)
    return badInput(sc.path + ": a 'kind: shapes' scenario has nothing to plan");
  PlannerSettings base = sc.planner;
  if (o.time_limit > 0.0)
    base.time_limit = o.time_limit;
  const std::string log_path = o.log.empty() ? "out/bench_plan_" + sc.name + ".log" : o.log;

  std::vector<Variant> variants;
  variants.push_back({"QuasiStaticPRM", "defvol", base, {}});
  if (o.compare_paper) {
    PlannerSettings paper = base;
    paper.solver = SolverKind::kConjugateGradient;
    paper.warm_start = false;
    paper.cache = false;
    variants.push_back({"PaperPRM", "paper scheme", paper, {}});
  }

  const std::time_t now = std::time(nullptr);
  char started[32];
  std::strftime(started, sizeof started, "%Y-%m-%dT%H:%M:%S", std::gmtime(&now));
  const auto t0 = std::chrono::steady_clock::now();
  fmt::print("bench plan {}: {} runs from seed {}, time limit {:g} s per run\n", sc.name, o.runs,
             o.first_seed, base.time_limit);
  for (int i = 0; i < o.runs; ++i) {
    const std::uint64_t seed = o.first_seed + static_cast<std::uint64_t>(i);
    for (Variant& v : variants) {  // interleaved, so drifts in machine load hit both alike
      PlannerSettings s = v.settings;
      s.seed = seed;
      CollisionWorld world;
      addObstacles(sc, world);
      const PlanResult r = plan(planningProblem(sc), world, s);
      v.runs.push_back({seed, r.report});
      fmt::print("  seed {:<4} {:<14} {:<12} {:8.3f} s  {:5} nodes\n", seed, v.label,
                 toString(r.report.status), r.report.seconds, r.report.nodes);
      std::fflush(stdout);
    }
  }
  const double total = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  fmt::print("{:<14} {:>7} {:>10} {:>10} {:>14} {:>16}\n", "planner", "solved", "median s",
             "mean s", "median length", "median max E [J]");
  for (const Variant& v : variants)
    printSummary(v, base.time_limit);
  if (o.compare_paper) {
    std::vector<double> ours, paper;
    for (const Run& r : variants[0].runs)
      ours.push_back(runTime(r, base.time_limit));
    for (const Run& r : variants[1].runs)
      paper.push_back(runTime(r, base.time_limit));
    fmt::print("median time ratio paper scheme / defvol: {:.1f}x{}\n", median(paper) / median(ours),
               std::any_of(variants[1].runs.begin(), variants[1].runs.end(),
                           [](const Run& r) { return r.report.status != PlanStatus::kSolved; })
                   ? " (at least: unsolved paper runs count at the time limit)"
                   : "");
  }

  if (auto ok =
          writeTextFile(log_path, benchmarkLog(sc, variants, base.time_limit, total, started));
      !ok)
    return badInput(ok.error().message);
  fmt::print("wrote {} (OMPL benchmark log: ompl_benchmark_statistics.py {} -d bench.db)\n",
             log_path, log_path);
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
      ->check(CLI::Range(std::uint64_t{1}, std::uint64_t{1} << 62));
  cmd->add_option("--time-limit", opts->time_limit, "seconds per run (default: the scenario's)")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--log", opts->log, "benchmark log file (default out/bench_plan_NAME.log)");
  cmd->add_flag("--compare-paper", opts->compare_paper,
                "also run the paper's scheme: no warm start, no cache, CG");
  return [opts]() -> int { return runBenchPlan(*opts); };
}

}  // namespace defvol::app
