#pragma once
// The folder a sweep writes (docs/sweeps.md), shared by every runner — `sweep run` on this
// machine, Slurm array tasks, Kubernetes pods — over a shared file system:
//
//   DIR/sweep.json         the manifest's expansion; every task checks it belongs to it
//   DIR/tasks/I/           task I, complete: task.json, report.json, run.log, path.json if solved
//   DIR/tasks/.I.HOST.PID  task I being written, renamed to tasks/I when whole
//   DIR/failed/I.txt       why task I could not run (removed when it completes later)
//   DIR/logs/              the runners' output, one file per task
//   DIR/merged/            `sweep merge`: one OMPL log per scenario, summary.txt, summary.json
//
// A task's folder appears whole by one rename, so "tasks/I exists" is "task I is complete":
// a task killed at any moment leaves at most a dot-folder, which merge ignores and the next task
// started on the same host removes once its process is gone. Nothing else is shared between tasks,
// so no locks are needed.
#include <nlohmann/json.hpp>
#include <string>

#include "core/result.h"
#include "experiments/sweep_manifest.h"

namespace defvol {

/// DIR/tasks/I.
std::string sweepTaskFolder(const std::string& dir, long long index);
/// DIR/failed/I.txt.
std::string sweepFailureFile(const std::string& dir, long long index);

/// Whether task I has its complete result.
bool sweepTaskComplete(const std::string& dir, long long index);

/// DIR/tasks/I/task.json as an object, or null when there is none or it is unreadable (for
/// progress lines and listings; the merge checks it properly).
nlohmann::json readTaskRecord(const std::string& dir, long long index);

/// sweep.json's content: the manifest's name and file, scenarios, settings (with their planner
/// keys as YAML), seeds, time limit, threads and the task count.
nlohmann::json sweepPlanJson(const SweepManifest& manifest);

/// Makes DIR a folder of this manifest's sweep: writes DIR/sweep.json when there is none (two
/// tasks starting at once: one wins, the other finds it equal), or checks that the one there is
/// this manifest's (its content; the file may have moved) — so results of different sweeps
/// never mix in one folder.
Status claimSweepFolder(const std::string& dir, const SweepManifest& manifest);

/// DIR/sweep.json, read and checked (for `sweep merge`, which has no manifest).
Result<nlohmann::json> readSweepPlan(const std::string& dir);

/// Removes the scratch folders under DIR/tasks that a process of this host left when it was
/// killed outright (SIGKILL, the OOM killer, a lost node's reboot): those named for this host
/// whose process no longer exists. Another host's are left alone, since its pids are not ours
/// to ask about. Returns how many were removed.
int removeStaleScratch(const std::string& dir);

/// A fresh, empty temporary folder for task I under DIR/tasks (a dot-folder named for this host
/// and process), after removing this host's stale ones.
Result<std::string> newTaskScratch(const std::string& dir, long long index);

/// Renames the scratch folder to DIR/tasks/I. If another run of the same task completed first,
/// the scratch is removed and its result kept. Removes DIR/failed/I.txt.
Status commitTask(const std::string& dir, long long index, const std::string& scratch);

/// Writes DIR/failed/I.txt with the reason (whole), for merge to list.
void recordTaskFailure(const std::string& dir, long long index, const std::string& reason);

}  // namespace defvol
