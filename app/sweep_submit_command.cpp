// `defvol sweep slurm` and `defvol sweep k8s`: the sweep's tasks handed to a cluster's scheduler.
// Slurm gets an array job whose tasks call `defvol sweep task` and a merge job that waits for them
// (afterok); Kubernetes gets an Indexed Job manifest to apply. defvol adds no distribution layer of
// its own: the tasks share nothing but the sweep folder (output/sweep_folder.h).

#include <fmt/core.h>

#include <algorithm>
#include <cctype>
#include <filesystem>

#include "app/batch_scripts.h"
#include "app/commands.h"
#include "app/sweep_support.h"
#include "core/external_program.h"
#include "core/subprocess.h"
#include "experiments/sweep_folder.h"
#include "experiments/sweep_merge.h"
#include "output/json_file.h"

namespace defvol::app {

namespace {

namespace fs = std::filesystem;

struct SweepSlurmOptions {
  std::string manifest;
  std::string out;
  std::string partition;
  int max_parallel = 0;  ///< 0: no limit beyond the cluster's
  long long tasks_per_job = 1;
  int threads = 0;  ///< 0: the manifest's
  bool dry_run = false;
};

std::string absolute(const std::string& path) {
  std::error_code ec;
  return fs::absolute(path, ec).lexically_normal().string();
}

/// The cluster's MaxArraySize (array indices must stay below it), 1001 when it cannot be asked.
long long maxArraySize() {
  Result<ProgramOutput> config = runProgram({"scontrol", "show", "config"});
  if (!config || config.value().exit_code != 0)
    return 1001;
  const std::string& text = config.value().out;
  const size_t at = text.find("MaxArraySize");
  if (at == std::string::npos)
    return 1001;
  const size_t eq = text.find('=', at);
  const long long n = eq == std::string::npos ? 0 : std::atoll(text.c_str() + eq + 1);
  return n > 1 ? n : 1001;
}

/// One sbatch call; returns the job id it printed (--parsable: "ID" or "ID;cluster").
Result<std::string> submit(const std::vector<std::string>& argv) {
  Result<ProgramOutput> r = runProgram(argv);
  if (!r)
    return Error{r.error().message + " (is Slurm's sbatch on PATH?)"};
  std::string id = r.value().out.substr(0, r.value().out.find_first_of(";\n"));
  if (r.value().exit_code != 0 || id.empty() ||
      !std::all_of(id.begin(), id.end(), [](unsigned char c) { return std::isdigit(c); })) {
    std::string err = r.value().err;
    while (!err.empty() && err.back() == '\n')
      err.pop_back();
    return Error{"sbatch failed (exit " + std::to_string(r.value().exit_code) + "): " + err};
  }
  return id;
}

std::string commandLine(const std::vector<std::string>& argv) {
  std::string line;
  for (const std::string& a : argv)
    line += (line.empty() ? "" : " ") + shellQuote(a);
  return line;
}

/// The sbatch command lines for the pending tasks: array task J of an array with offset F runs
/// tasks F + J·K … F + J·K + K - 1, and is submitted when any of them is pending; one array per
/// MaxArraySize array tasks, each with its offset as the script's argument.
std::vector<std::vector<std::string>> arrayCommands(const SweepSlurmOptions& o,
                                                    const std::vector<long long>& pending,
                                                    const std::string& script) {
  const long long k = o.tasks_per_job;
  const long long block = maxArraySize() * k;  // tasks per array
  std::vector<std::vector<std::string>> commands;
  for (size_t p = 0; p < pending.size();) {
    const long long offset = pending[p] / block * block;
    std::vector<long long> ids;
    for (; p < pending.size() && pending[p] < offset + block; ++p) {
      const long long id = (pending[p] - offset) / k;
      if (ids.empty() || ids.back() != id)
        ids.push_back(id);
    }
    std::string array = indexRanges(ids);
    if (o.max_parallel > 0)
      array += "%" + std::to_string(o.max_parallel);
    commands.push_back(
        {"sbatch", "--parsable", "--array=" + array, script, std::to_string(offset)});
  }
  return commands;
}

/// Prints what would be submitted.
void printDryRun(const std::vector<std::vector<std::string>>& arrays,
                 std::vector<std::string> merge, const std::string& merge_script) {
  for (const auto& argv : arrays)
    fmt::print("would run: {}\n", commandLine(argv));
  if (!arrays.empty())
    merge.push_back("--dependency=afterok:JOBS");
  merge.push_back(merge_script);
  fmt::print("would run: {}\n", commandLine(merge));
}

/// Submits the arrays, then the merge after them all; exit code 0, or 2 when sbatch refused
/// (after saying which arrays it had already accepted).
int submitAll(const std::vector<std::vector<std::string>>& arrays, std::vector<std::string> merge,
              const std::string& merge_script, const std::string& out) {
  std::string dependency;
  for (const auto& argv : arrays) {
    Result<std::string> id = submit(argv);
    if (!id)
      return badInput(id.error().message);
    fmt::print("submitted array job {} ({})\n", id.value(), argv[2]);
    std::fflush(stdout);
    dependency += (dependency.empty() ? "--dependency=afterok:" : ":") + id.value();
  }
  if (!dependency.empty())
    merge.push_back(dependency);
  merge.push_back(merge_script);
  Result<std::string> merge_id = submit(merge);
  if (!merge_id)
    return badInput(merge_id.error().message);
  fmt::print("submitted merge job {} (after the array{}); its table: {}/logs/merge-{}.out\n",
             merge_id.value(), arrays.empty() ? ": none was needed" : " ends well", out,
             merge_id.value());
  return 0;
}

/// The sweep's Slurm scripts in OUT/slurm; the tasks' log folder.
Status writeSlurmScripts(const BatchJob& job, const std::string& task_script,
                         const std::string& merge_script) {
  if (auto ok = writeTextFile(task_script, slurmTaskScript(job)); !ok)
    return ok;
  if (auto ok = writeTextFile(merge_script, slurmMergeScript(job)); !ok)
    return ok;
  std::error_code ec;
  fs::create_directories(fs::path(job.out) / "logs", ec);
  if (ec)
    return Error{"cannot create " + job.out + "/logs: " + ec.message()};
  return Ok{};
}

int runSweepSlurm(const SweepSlurmOptions& o) {
  Result<CheckedSweep> checked = loadSweepChecked(o.manifest);
  if (!checked)
    return badInput(checked.error().message);
  const SweepManifest& m = checked.value().manifest;
  const std::string out = absolute(o.out);
  if (auto ok = claimSweepFolder(out, m); !ok)
    return badInput(ok.error().message);
  // Slurm takes minutes; a year is beyond any partition's limit already.
  const long long minutes =
      std::min(o.tasks_per_job * taskMinutes(checked.value().longest_time_limit), 525'600LL);
  const BatchJob job{m.name,
                     selfExecutable(),
                     absolute(o.manifest),
                     out,
                     o.threads > 0 ? o.threads : m.threads,
                     static_cast<int>(minutes),
                     o.partition,
                     o.tasks_per_job,
                     m.taskCount()};
  const std::string task_script = (fs::path(out) / "slurm" / "task.sbatch").string();
  const std::string merge_script = (fs::path(out) / "slurm" / "merge.sbatch").string();
  if (auto ok = writeSlurmScripts(job, task_script, merge_script); !ok)
    return badInput(ok.error().message);
  std::vector<long long> pending;
  for (long long i = 0; i < m.taskCount(); ++i) {
    if (!sweepTaskComplete(out, i))
      pending.push_back(i);
  }
  fmt::print("sweep {}: {} tasks, {} to run; wrote {} and {}\n", m.name, m.taskCount(),
             pending.size(), task_script, merge_script);
  const auto arrays = arrayCommands(o, pending, task_script);
  const std::vector<std::string> merge = {"sbatch", "--parsable", "--kill-on-invalid-dep=yes"};
  if (o.dry_run) {
    printDryRun(arrays, merge, merge_script);
    return 0;
  }
  return submitAll(arrays, merge, merge_script, out);
}

struct SweepK8sOptions {
  std::string manifest;
  std::string out;
  std::string image;
  std::string claim;
  std::string mount_path;
  std::string file;  ///< "" : OUT/k8s/job.yaml
  int parallelism = 2;
  int threads = 0;
};

/// A Kubernetes object name: lower-case letters, digits and '-', at most 63 characters.
std::string dnsLabel(const std::string& name) {
  std::string label;
  for (const char c : name)
    label += std::isalnum(static_cast<unsigned char>(c))
                 ? static_cast<char>(std::tolower(static_cast<unsigned char>(c)))
                 : '-';
  return label.substr(0, 56);  // "defvol-" + 56
}

bool under(const std::string& path, const std::string& folder) {
  const fs::path rel = fs::path(path).lexically_relative(folder);
  return !rel.empty() && *rel.begin() != "..";
}

int runSweepK8s(const SweepK8sOptions& o) {
  Result<CheckedSweep> checked = loadSweepChecked(o.manifest);
  if (!checked)
    return badInput(checked.error().message);
  const SweepManifest& m = checked.value().manifest;
  const std::string mount = absolute(o.mount_path);
  KubernetesJob job{BatchJob{dnsLabel(m.name), "defvol", absolute(o.manifest), absolute(o.out),
                             o.threads > 0 ? o.threads : m.threads, 0, ""},
                    m.taskCount(),
                    o.parallelism,
                    o.image,
                    o.claim,
                    mount};
  std::vector<std::string> paths = {job.batch.manifest, job.batch.out};
  paths.insert(paths.end(), m.scenarios.begin(), m.scenarios.end());
  for (const std::string& p : paths) {
    if (!under(p, mount))
      return badInput(p + " is not under --mount-path " + mount +
                      ": the pods see only the claim, mounted there; keep the manifest, its "
                      "scenarios and --out on it");
  }
  const std::string file =
      o.file.empty() ? (fs::path(job.batch.out) / "k8s" / "job.yaml").string() : o.file;
  if (auto ok = writeTextFile(file, kubernetesIndexedJob(job)); !ok)
    return badInput(ok.error().message);
  fmt::print(
      "wrote {}: an Indexed Job of {} pods, {} at a time\n"
      "  kubectl apply -f {}   then, when it completes:   defvol sweep merge {}\n",
      file, m.taskCount(), o.parallelism, file, job.batch.out);
  return 0;
}

}  // namespace

Runner addSweepSlurmCommand(CLI::App& sweep) {
  auto opts = std::make_shared<SweepSlurmOptions>();
  CLI::App* cmd = sweep.add_subcommand(
      "slurm",
      "Submit the sweep to Slurm: writes DIR/slurm/task.sbatch and merge.sbatch, submits an "
      "array job (sbatch --array=...%N) of the tasks not yet complete in DIR, and a merge job "
      "that runs after it ends well (--dependency=afterok). --dry-run writes the scripts and "
      "prints the sbatch commands only.");
  cmd->add_option("manifest", opts->manifest, "the sweep manifest (YAML)")->required();
  cmd->add_option("--out", opts->out, "the sweep folder, on a file system the nodes share")
      ->required();
  cmd->add_option("--partition", opts->partition, "the partition (default: the cluster's)");
  cmd->add_option("--max-parallel", opts->max_parallel, "array tasks running at a time (%N)")
      ->check(CLI::Range(1, 1000000));
  cmd->add_option("--threads", opts->threads,
                  "threads (and CPUs asked) per task (default: the manifest's, 1 unless set)")
      ->check(CLI::Range(1, 256));
  cmd->add_option("--tasks-per-job", opts->tasks_per_job,
                  "sweep tasks each array task runs in turn (Slurm spends about a second per job "
                  "it starts: worth it for tasks of seconds)")
      ->capture_default_str()
      ->check(CLI::Range(1LL, 100000LL));
  cmd->add_flag("--dry-run", opts->dry_run, "write the scripts, submit nothing");
  return [opts]() -> int { return runSweepSlurm(*opts); };
}

Runner addSweepK8sCommand(CLI::App& sweep) {
  auto opts = std::make_shared<SweepK8sOptions>();
  CLI::App* cmd = sweep.add_subcommand(
      "k8s",
      "Write a Kubernetes Indexed Job (batch/v1) running one `defvol sweep task` pod per task "
      "(JOB_COMPLETION_INDEX) on a PersistentVolumeClaim that holds the manifest, its scenarios "
      "and DIR at the same paths; apply it with kubectl. Not run by defvol.");
  cmd->add_option("manifest", opts->manifest, "the sweep manifest (YAML)")->required();
  cmd->add_option("--out", opts->out, "the sweep folder, on the claim")->required();
  cmd->add_option("--image", opts->image, "a container image with defvol on its PATH")->required();
  cmd->add_option("--claim", opts->claim, "the PersistentVolumeClaim's name")->required();
  cmd->add_option("--mount-path", opts->mount_path,
                  "where the pods mount the claim; the manifest, scenarios and --out lie under it")
      ->required();
  cmd->add_option("--parallelism", opts->parallelism, "pods at a time")
      ->capture_default_str()
      ->check(CLI::Range(1, 100000));
  cmd->add_option("--threads", opts->threads, "threads (and CPUs requested) per pod")
      ->check(CLI::Range(1, 256));
  cmd->add_option("--file", opts->file, "where to write the Job (default: DIR/k8s/job.yaml)");
  return [opts]() -> int { return runSweepK8s(*opts); };
}

}  // namespace defvol::app
