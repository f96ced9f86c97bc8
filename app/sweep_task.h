#pragma once
// One task of a sweep, run in this process: `defvol sweep task` calls it in every runner (a
// `sweep run` worker, a Slurm array task, a Kubernetes pod).
#include <string>

#include "experiments/sweep_manifest.h"

namespace defvol::app {

/// Plans task `index` of the manifest and commits DIR/tasks/I whole: task.json, report.json,
/// run.log (an OMPL benchmark log of the one run) and path.json when solved. A task already
/// complete is skipped. Returns 0 when the task has its result (solved or not), 1 when it could
/// not run (its scenario does not load, a file cannot be written, or it was interrupted — then
/// nothing of it is kept), after saying why on stderr and, for failures, in DIR/failed/I.txt.
///   threads  edge-checking threads (the plan does not depend on it)
int runSweepTask(const SweepManifest& manifest, long long index, const std::string& out,
                 int threads);

}  // namespace defvol::app
