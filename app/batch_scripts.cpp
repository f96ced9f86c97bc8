#include "app/batch_scripts.h"

#include <fmt/core.h>
#include <yaml-cpp/yaml.h>

#include <cmath>

#include "core/external_program.h"

namespace defvol::app {

namespace {

/// The #SBATCH lines both jobs share.
std::string commonHeader(const BatchJob& job, const std::string& name, const std::string& output) {
  std::string h = "#!/bin/bash\n";
  h += "#SBATCH --job-name=" + name + "\n";
  h += "#SBATCH --output=" + output + "\n";
  h += "#SBATCH --ntasks=1\n";
  if (!job.partition.empty())
    h += "#SBATCH --partition=" + job.partition + "\n";
  return h;
}

}  // namespace

std::string slurmTaskScript(const BatchJob& job) {
  std::string s = commonHeader(job, "defvol-" + job.name, job.out + "/logs/slurm-%A_%a.out");
  s += fmt::format("#SBATCH --cpus-per-task={}\n", job.threads);
  if (job.minutes > 0)
    s += fmt::format("#SBATCH --time={}\n", job.minutes);
  const std::string defvol = shellQuote(job.defvol), manifest = shellQuote(job.manifest),
                    out = shellQuote(job.out);
  const auto fill = [&](const char* text) {
    return fmt::format(fmt::runtime(text), fmt::arg("name", job.name), fmt::arg("defvol", defvol),
                       fmt::arg("manifest", manifest), fmt::arg("out", out),
                       fmt::arg("threads", job.threads), fmt::arg("k", job.tasks_per_job),
                       fmt::arg("n", job.task_count));
  };
  s += fill(
      "# Written by `defvol sweep slurm` for the sweep {name}. This script's argument is the\n"
      "# array's offset (a sweep larger than the cluster's MaxArraySize is several arrays).\n"
      "# A task already complete in the sweep folder is skipped, so resubmitting resumes; scancel\n"
      "# (SIGTERM) stops a task cleanly and keeps nothing of it.\n"
      "set -euo pipefail\n");
  if (job.tasks_per_job <= 1)
    return s + fill(
                   "# One sweep task per array task: index SLURM_ARRAY_TASK_ID + the offset.\n"
                   "exec {defvol} sweep task {manifest} --out {out} --threads {threads} \\\n"
                   "  --index-offset \"${{1:-0}}\"\n");
  return s + fill(
                 "# {k} sweep tasks per array task, one after the other; the array task fails if "
                 "one did.\n"
                 "first=$(( ${{1:-0}} + SLURM_ARRAY_TASK_ID * {k} ))\n"
                 "status=0\n"
                 "for (( i = first; i < first + {k} && i < {n}; i++ )); do\n"
                 "  {defvol} sweep task {manifest} --out {out} --threads {threads} --index \"$i\" "
                 "|| status=1\n"
                 "done\n"
                 "exit \"$status\"\n");
}

std::string slurmMergeScript(const BatchJob& job) {
  std::string s =
      commonHeader(job, "defvol-" + job.name + "-merge", job.out + "/logs/merge-%j.out");
  s += "#SBATCH --time=30\n";
  s += fmt::format(
      "# Written by `defvol sweep slurm` for the sweep {name}: runs once every array task has\n"
      "# ended well (afterok); the table is in the output file and in the sweep folder's\n"
      "# merged/summary.txt.\n"
      "set -euo pipefail\n"
      "exec {defvol} sweep merge {out}\n",
      fmt::arg("name", job.name), fmt::arg("defvol", shellQuote(job.defvol)),
      fmt::arg("out", shellQuote(job.out)));
  return s;
}

int taskMinutes(double longest_time_limit) {
  return static_cast<int>(std::ceil(1.5 * longest_time_limit / 60.0)) + 5;
}

std::string kubernetesIndexedJob(const KubernetesJob& k) {
  const BatchJob& b = k.batch;
  std::vector<std::string> command = {b.defvol, "sweep", "task",      b.manifest,
                                      "--out",  b.out,   "--threads", std::to_string(b.threads)};
  YAML::Emitter y;
  y << YAML::Comment(
      "Written by `defvol sweep k8s` for the sweep " + b.name +
      ": one pod per task, its index from JOB_COMPLETION_INDEX. The claim must hold the "
      "manifest, its scenarios and meshes and the sweep folder at the paths below. Apply with "
      "kubectl apply -f; merge with `defvol sweep merge " +
      b.out + "` when it completes.");
  y << YAML::Newline << YAML::BeginMap;
  y << YAML::Key << "apiVersion" << YAML::Value << "batch/v1";
  y << YAML::Key << "kind" << YAML::Value << "Job";
  y << YAML::Key << "metadata" << YAML::Value << YAML::BeginMap;
  y << YAML::Key << "name" << YAML::Value << "defvol-" + b.name;
  y << YAML::EndMap;
  y << YAML::Key << "spec" << YAML::Value << YAML::BeginMap;
  y << YAML::Key << "completionMode" << YAML::Value << "Indexed";
  y << YAML::Key << "completions" << YAML::Value << k.completions;
  y << YAML::Key << "parallelism" << YAML::Value << k.parallelism;
  // A failed pod is retried (a task that could not run exits 1); complete ones are skipped.
  y << YAML::Key << "backoffLimit" << YAML::Value << std::max<long long>(6, k.completions / 10);
  y << YAML::Key << "template" << YAML::Value << YAML::BeginMap;
  y << YAML::Key << "spec" << YAML::Value << YAML::BeginMap;
  y << YAML::Key << "restartPolicy" << YAML::Value << "Never";
  y << YAML::Key << "containers" << YAML::Value << YAML::BeginSeq << YAML::BeginMap;
  y << YAML::Key << "name" << YAML::Value << "task";
  y << YAML::Key << "image" << YAML::Value << k.image;
  y << YAML::Key << "command" << YAML::Value << YAML::Flow << command << YAML::Block;
  y << YAML::Key << "resources" << YAML::Value << YAML::BeginMap;
  y << YAML::Key << "requests" << YAML::Value << YAML::BeginMap;
  y << YAML::Key << "cpu" << YAML::Value << YAML::DoubleQuoted << std::to_string(b.threads);
  y << YAML::EndMap << YAML::EndMap;
  y << YAML::Key << "volumeMounts" << YAML::Value << YAML::BeginSeq << YAML::BeginMap;
  y << YAML::Key << "name" << YAML::Value << "sweep";
  y << YAML::Key << "mountPath" << YAML::Value << k.mount_path;
  y << YAML::EndMap << YAML::EndSeq;
  y << YAML::EndMap << YAML::EndSeq;  // the container, containers
  y << YAML::Key << "volumes" << YAML::Value << YAML::BeginSeq << YAML::BeginMap;
  y << YAML::Key << "name" << YAML::Value << "sweep";
  y << YAML::Key << "persistentVolumeClaim" << YAML::Value << YAML::BeginMap;
  y << YAML::Key << "claimName" << YAML::Value << k.claim;
  y << YAML::EndMap << YAML::EndMap << YAML::EndSeq;
  y << YAML::EndMap << YAML::EndMap;  // pod spec, template
  y << YAML::EndMap << YAML::EndMap;  // job spec, document
  return std::string(y.c_str()) + "\n";
}

}  // namespace defvol::app
