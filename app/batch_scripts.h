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
  int minutes = 0;        ///< per task (Slurm --time); 0: the partition's default
  std::string partition;  ///< "" for the cluster's default
};

/// The array job's script: each array task runs `defvol sweep task` for index
/// SLURM_ARRAY_TASK_ID + its first argument (the array's offset), output in
/// OUT/logs/slurm-%A_%a.out.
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
