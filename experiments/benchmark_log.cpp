#include "experiments/benchmark_log.h"

#include <fmt/core.h>
#include <ompl/base/PlannerStatus.h>
#include <ompl/config.h>

#include <algorithm>
#include <cassert>
#include <cmath>
#include <ctime>
#include <sstream>

#include "core/host_name.h"
#include "experiments/ompl_log.h"
#include "scenario/scenario_world.h"

namespace defvol {

namespace {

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

/// x as a C++ stream prints it (6 significant digits), as OMPL writes its measurements.
std::string streamed(double x) {
  std::ostringstream out;
  out << x;
  return out.str();
}

}  // namespace

PlanningProblem variantProblem(const Scenario& sc, const BenchmarkVariant& v) {
  PlanningProblem problem = sc.problem;
  if (!v.model.empty()) {
    [[maybe_unused]] const Status known = problem.object.setModel(v.model);
    assert(known.ok());  // the commands pass only names they checked
  }
  return problem;
}

PlanResult planRun(const Scenario& sc, BenchmarkVariant& v, std::uint64_t seed,
                   const std::atomic<bool>* stop) {
  PlannerSettings s = v.settings;
  s.seed = seed;
  PlanCallbacks callbacks;
  callbacks.stop = stop;
  PlanResult r = planScenario(sc, variantProblem(sc, v), s, callbacks);
  if (r.report.status != PlanStatus::kInterrupted)
    v.runs.push_back({seed, r.report});
  return r;
}

double runTime(const BenchmarkRun& r, double limit) {
  return r.report.status == PlanStatus::kSolved ? r.report.seconds
                                                : std::max(limit, r.report.seconds);
}

bool quantileIsLowerBound(long long runs, long long solved, double q) {
  const double at = q * static_cast<double>(runs - 1);
  return static_cast<long long>(std::ceil(at)) >= solved;
}

std::string utcTimestamp() {
  const std::time_t now = std::time(nullptr);
  char started[32];
  std::strftime(started, sizeof started, "%Y-%m-%dT%H:%M:%S", std::gmtime(&now));
  return started;
}

namespace {

/// One variant's planner block: its settings as common properties, one row per run.
OmplLogPlanner logPlanner(const BenchmarkVariant& v, double limit) {
  OmplLogPlanner p;
  p.name = "geometric_" + v.name;
  const PlannerSettings& s = v.settings;
  // Sorted by key, as OMPL writes them (a std::map there).
  p.common = {{"cache", s.cache ? "1" : "0"},
              {"enhancement_nodes", std::to_string(s.enhancement_nodes)},
              {"neighbours", std::to_string(s.neighbours)},
              {"nodes_per_deformation", std::to_string(s.nodes_per_deformation)},
              {"resolution", fmt::format("{}", s.resolution)},
              {"solver", toString(s.solver)},
              {"warm_start", s.warm_start ? "1" : "0"}};
  // Sorted by name, as OMPL sorts them.
  p.properties = {"collision_time REAL",  "edges_tried INTEGER", "graph_motions INTEGER",
                  "graph_states INTEGER", "max_energy REAL",     "minimization_time REAL",
                  "path_length REAL",     "seed INTEGER",        "simplification_time REAL",
                  "solved BOOLEAN",       "status ENUM",         "time REAL"};
  for (const BenchmarkRun& run : v.runs) {
    const PlanReport& r = run.report;
    const bool solved = r.status == PlanStatus::kSolved;
    p.runs.push_back({streamed(r.stats.work.collision_seconds), std::to_string(r.stats.edges.tried),
                      std::to_string(r.edges), std::to_string(r.nodes),
                      solved ? fmt::format("{}", r.max_energy) : "",
                      streamed(r.stats.work.minimization_seconds),
                      solved ? fmt::format("{}", r.length) : "", std::to_string(run.seed),
                      streamed(r.phases.smoothing), solved ? "1" : "0",
                      std::to_string(statusEnum(r.status)), streamed(runTime(run, limit))});
  }
  return p;
}

}  // namespace

std::string benchmarkLog(const Scenario& sc, const std::vector<BenchmarkVariant>& variants,
                         double limit, double total_seconds, const std::string& started) {
  OmplLog log;
  // Debian's config.h leaves OMPL_VERSION empty; the numbers are set.
  log.version = fmt::format("{}.{}.{}", OMPL_MAJOR_VERSION, OMPL_MINOR_VERSION, OMPL_PATCH_VERSION);
  log.experiment = "defvol_" + sc.name;
  log.host = hostName();
  log.started = started;
  log.setup = fmt::format("scenario {}\nlattice {}x{}x{}\n", sc.path, sc.problem.object.dims[0],
                          sc.problem.object.dims[1], sc.problem.object.dims[2]);
  log.seed = variants.front().runs.front().seed;
  log.time_limit = limit;
  log.runs_per_planner = static_cast<long long>(variants.front().runs.size());
  log.total_seconds = total_seconds;
  std::vector<std::string> status = {"status"};
  for (int i = 0; i < ompl::base::PlannerStatus::TYPE_COUNT; ++i)
    status.push_back(
        ompl::base::PlannerStatus(static_cast<ompl::base::PlannerStatus::StatusType>(i))
            .asString());
  log.enums.push_back(status);
  for (const BenchmarkVariant& v : variants)
    log.planners.push_back(logPlanner(v, limit));
  return omplLogText(log);
}

}  // namespace defvol
