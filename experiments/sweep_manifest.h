#pragma once
// Sweep manifests (YAML, docs/sweeps.md): scenarios × named settings × seeds, expanded into a
// numbered list of tasks that `defvol sweep task` runs one at a time — on this machine, in a Slurm
// array or in a Kubernetes Indexed Job, with the same numbers everywhere.
//
// Task numbering, the contract every runner and the merge share:
//   index = (scenario · #settings + setting) · #seeds + seed_position
// so a scenario's tasks are contiguous and a setting's seeds are in order. Errors name
// file:line:column, as scenario files do.
#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <string>
#include <vector>

#include "core/result.h"
#include "planning/configuration.h"
#include "scenario/scenario.h"

namespace defvol {

/// The largest manifest file read, and the most tasks one may expand into (a Slurm cluster's
/// MaxArraySize is typically 1001 to a few 100 000; `sweep slurm` splits into several arrays).
constexpr std::uintmax_t kMaxSweepManifestBytes = 1u << 20;
constexpr long long kMaxSweepTasks = 10'000'000;

/// One named way of planning every scenario: the planner as the scenario has it, optionally the
/// classic PRM (bench suite --classic), another object model, and planner keys overridden.
struct SweepSetting {
  std::string name;         ///< names the planner in the OMPL log (geometric_QuasiStaticPRM_<name>)
  bool classic = false;     ///< the classic PRM, with the paper's springs unless `model` says
  std::string model;        ///< "springs", "paper", "fem", or "" for the scenario's own
  YAML::Node planner;       ///< a `planner:` mapping applied last, or a null node
  std::string planner_key;  ///< its dotted path in the manifest ("settings[1].planner")
};

struct SweepManifest {
  std::string path;                            ///< the file, as given
  std::string name;                            ///< `name:`, or the file's stem
  std::vector<std::string> scenarios;          ///< absolute paths, in the manifest's order
  std::vector<SourceLocation> scenario_where;  ///< where each was named
  std::vector<SweepSetting> settings;          ///< at least one ("default" when none is given)
  std::vector<std::uint64_t> seeds;            ///< in the manifest's order, distinct
  double time_limit = 0.0;                     ///< seconds per task; 0: each scenario's
  int threads = 1;                             ///< per task: array tasks share a node's cores

  long long taskCount() const {
    return static_cast<long long>(scenarios.size() * settings.size() * seeds.size());
  }
};

/// One task: which scenario, setting and seed the index stands for.
struct SweepTask {
  long long index = 0;
  int scenario = 0;
  int setting = 0;
  std::uint64_t seed = 0;
};

/// The task of an index in [0, taskCount()).
SweepTask sweepTask(const SweepManifest& manifest, long long index);

/// Reads and checks a manifest: keys, types, ranges, scenario files that exist (paths relative
/// to the manifest's folder), distinct seeds and setting names. Does not read the scenarios.
Result<SweepManifest> loadSweepManifest(const std::string& path);

/// The same from text in memory; `path` names it in messages and anchors relative paths.
Result<SweepManifest> parseSweepManifest(const std::string& text, const std::string& path);

/// The planner settings a task plans with: the scenario's own, then the setting's classic PRM
/// and planner keys, then the manifest's time limit, threads and the task's seed.
Result<PlannerSettings> sweepPlannerSettings(const SweepManifest& manifest, const SweepTask& task,
                                             const PlannerSettings& scenario_planner);

}  // namespace defvol
