#include "output/benchmark_log.h"

#include <fmt/core.h>
#include <ompl/base/PlannerStatus.h>
#include <ompl/config.h>
#include <unistd.h>

#include <algorithm>
#include <cassert>
#include <cmath>
#include <ctime>
#include <map>
#include <sstream>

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

std::string hostName() {
  char name[256] = {};
  return gethostname(name, sizeof name - 1) == 0 ? name : "unknown";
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
  CollisionWorld world;
  addObstacles(sc, world);
  PlanCallbacks callbacks;
  callbacks.stop = stop;
  PlanResult r = plan(variantProblem(sc, v), world, s, callbacks);
  if (r.report.status != PlanStatus::kInterrupted)
    v.runs.push_back({seed, r.report});
  return r;
}

double runTime(const BenchmarkRun& r, double limit) {
  return r.report.status == PlanStatus::kSolved ? r.report.seconds
                                                : std::max(limit, r.report.seconds);
}

double median(std::vector<double> v) {
  return quantile(std::move(v), 0.5);
}

double quantile(std::vector<double> v, double q) {
  if (v.empty())
    return 0.0;
  std::sort(v.begin(), v.end());
  const double at = q * static_cast<double>(v.size() - 1);
  const size_t below = static_cast<size_t>(std::floor(at));
  const size_t above = std::min(below + 1, v.size() - 1);
  return v[below] + (at - static_cast<double>(below)) * (v[above] - v[below]);
}

std::string utcTimestamp() {
  const std::time_t now = std::time(nullptr);
  char started[32];
  std::strftime(started, sizeof started, "%Y-%m-%dT%H:%M:%S", std::gmtime(&now));
  return started;
}

std::string benchmarkLog(const Scenario& sc, const std::vector<BenchmarkVariant>& variants,
                         double limit, double total_seconds, const std::string& started) {
  std::ostringstream out;
  // Debian's config.h leaves OMPL_VERSION empty; the numbers are set.
  out << "OMPL version " << OMPL_MAJOR_VERSION << "." << OMPL_MINOR_VERSION << "."
      << OMPL_PATCH_VERSION << "\n";
  out << "Experiment defvol_" << sc.name << "\n";
  out << "0 experiment properties\n";
  out << "Running on " << hostName() << "\n";
  out << "Starting at " << started << "\n";
  out << "<<<|\nscenario " << sc.path << "\nlattice " << sc.problem.object.dims[0] << "x"
      << sc.problem.object.dims[1] << "x" << sc.problem.object.dims[2] << "\n|>>>\n";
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
  for (const BenchmarkVariant& v : variants) {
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
    for (const BenchmarkRun& run : v.runs) {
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

/// The planner as it was before the suite (defvol 13c3fc9), run with the paper's spring model:
/// the paper's PRM with K nearest neighbours and edges within components, the bridge test and
/// one workspace corridor for free objects; no rigid edges, no end shapes re-placed, no corridor
/// for face B, laying noise fixed.
PlannerSettings classicSettings(PlannerSettings s) {
  s.algorithm = PlannerAlgorithm::kPRM;
  s.rigid_neighbours = 0;
  s.connect_within_components = true;
  s.end_shape_fraction = 0.0;
  s.corridors = 1;
  s.face_b_corridor = false;
  s.narrow_laying = false;
  s.extend_query_ends = false;
  s.blend_probe = false;
  s.conservative_advancement = false;
  s.threads = 1;
  return s;
}

}  // namespace defvol
