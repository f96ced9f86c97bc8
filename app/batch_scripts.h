#pragma once
// The files `sweep slurm` and `sweep k8s` write: Slurm batch scripts for the array of tasks and
// the merge after it, a Kubernetes Indexed Job. Text builders only (nothing is run here), so the
// tests read exactly what a cluster would get. Every path is absolute and shell-quoted.
#include <string>
#include <vector>

namespace defvol::app {

struct BatchJob {
  std::string name;       ///< the sweep's name (job names defvol-NAME, defvol-NAME-merge)
  std::string defvol;     ///< the defvol executable, absolute
  std::string manifest;   ///< absolute
  std::string out;        ///< the sweep folder, absolute
  int threads = 1;        ///< per task
  int minutes = 0;        ///< per array task (Slurm --time); 0: the partition's default
  std::string partition;  ///< "" for the cluster's default
  /// Sweep tasks per array task, run one after the other (Slurm spends about a second on each
  /// job it starts: tasks of a second are better run a few per job).
  long long tasks_per_job = 1;
  long long task_count = 0;  ///< the sweep's, where the last array task stops
};

/// The array job's script: array task J runs `defvol sweep task` for the indices
/// OFFSET + J·K … OFFSET + J·K + K - 1 (OFFSET its first argument, K tasks_per_job; the last stops
/// at the task count), output in OUT/logs/slurm-%A_%a.out. With K = 1 the task replaces the
/// shell (exec), so scancel's SIGTERM reaches it alone.
std::string slurmTaskScript(const BatchJob& job);

/// The merge job's script: `defvol sweep merge OUT`.
std::string slurmMergeScript(const BatchJob& job);

/// Minutes for one task's Slurm --time: the longest time limit of its plans, half again for a
/// loaded node, and 5 minutes to read meshes and write results.
int taskMinutes(double longest_time_limit);

struct KubernetesJob {
  BatchJob batch;
  long long completions = 0;  ///< the task count
  int parallelism = 1;
  std::string image;       ///< a container image with defvol installed
  std::string claim;       ///< a PersistentVolumeClaim holding manifest, scenarios and out
  std::string mount_path;  ///< where the pods see the claim; the paths above lie under it
};

/// An Indexed Job (batch/v1): one pod per index, JOB_COMPLETION_INDEX set by Kubernetes.
std::string kubernetesIndexedJob(const KubernetesJob& job);

}  // namespace defvol::app
