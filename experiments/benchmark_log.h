#pragma once
// Planner runs as `bench plan` and `bench suite` collect them, their statistics, and the OMPL
// benchmark log they write (the format ompl_benchmark_statistics.py reads into a Planner Arena
// database).

#include <atomic>
#include <cstdint>
#include <string>
#include <vector>

#include "core/quantile.h"
#include "planning/classic_settings.h"  // the baseline the commands compare against
#include "planning/planner.h"
#include "scenario/scenario.h"

namespace defvol {

struct BenchmarkRun {
  std::uint64_t seed = 0;
  PlanReport report;
};

/// One planner configuration and its runs, in seed order.
struct BenchmarkVariant {
  std::string name;   ///< in the log: geometric_<name>
  std::string label;  ///< in the printed summary
  PlannerSettings settings;
  std::vector<BenchmarkRun> runs;
  /// The object model the variant plans with, a name LatticeSettings::setModel takes ("paper":
  /// the paper's springs; "fem"), or empty for the scenario's own.
  std::string model;
};

/// The scenario's problem as the variant plans it (with its model when it names one).
PlanningProblem variantProblem(const Scenario& scenario, const BenchmarkVariant& variant);

/// One run of the variant with this seed, in a fresh world of the scenario's obstacles; its
/// report is appended to variant.runs.
/// An interrupted run (stop raised, e.g. by Ctrl-C) is returned but not kept: it measured nothing.
PlanResult planRun(const Scenario& scenario, BenchmarkVariant& variant, std::uint64_t seed,
                   const std::atomic<bool>* stop = nullptr);

/// A run's time, counting an unsolved run at the time limit (so statistics that include one are
/// lower bounds).
double runTime(const BenchmarkRun& run, double limit);

/// Whether the q-quantile of `runs` run times (runTime: unsolved runs at the time limit, sorting
/// after the solved ones) is only a lower bound: when the order statistics it interpolates between
/// include an unsolved run.
bool quantileIsLowerBound(long long runs, long long solved, double q);

/// The current UTC time as the log's "Starting at" wants it: 2026-01-31T12:00:00.
std::string utcTimestamp();

/// OMPL's benchmark log, as ompl::tools::Benchmark::saveResultsToStream writes it, for the
/// variants' runs on one scenario.
///   limit          seconds per run
///   total_seconds  wall time spent on all runs
///   started        utcTimestamp() taken before the first run
std::string benchmarkLog(const Scenario& scenario, const std::vector<BenchmarkVariant>& variants,
                         double limit, double total_seconds, const std::string& started);

}  // namespace defvol
