#pragma once
// What the sweep verbs share: a manifest read with every scenario it lists checked, the task
// index a scheduler hands a task, and the merge printed.
#include <optional>
#include <string>
#include <vector>

#include "core/result.h"
#include "experiments/sweep_manifest.h"

namespace defvol::app {

/// A manifest whose scenarios have all been read.
struct CheckedSweep {
  SweepManifest manifest;
  std::vector<std::string> names;   ///< each scenario's name
  double longest_time_limit = 0.0;  ///< of any task [s]
};

/// The manifest, after loading each scenario it lists (a typo in the last scenario is found
/// before a thousand tasks are queued): errors name the manifest's line for the scenario.
Result<CheckedSweep> loadSweepChecked(const std::string& path);

/// The task index: --index when given, else SLURM_ARRAY_TASK_ID + offset, else
/// JOB_COMPLETION_INDEX (a Kubernetes Indexed Job); checked against the task count.
Result<long long> sweepTaskIndex(std::optional<long long> given, long long offset,
                                 long long task_count);

/// Merges DIR, writes DIR/merged and prints the table. Returns 0 when every task is complete,
/// 1 when some are missing, 2 for a folder that is not a sweep's.
int mergeAndPrint(const std::string& dir);

}  // namespace defvol::app
