// `defvol sweep run MANIFEST --out DIR --jobs N`: the sweep's tasks on this machine, N `defvol
// sweep task` processes at a time — the same processes, files and merge as on Slurm, so a sweep
// tried here runs unchanged on a cluster and the two give the same paths.

#include <fmt/core.h>
#include <sys/wait.h>
#include <unistd.h>

#include <csignal>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>

#include "app/commands.h"
#include "app/interrupt.h"
#include "app/sweep_support.h"
#include "core/stopwatch.h"
#include "core/subprocess.h"
#include "experiments/sweep_folder.h"

namespace defvol::app {

namespace {

namespace fs = std::filesystem;

struct SweepRunOptions {
  std::string manifest;
  std::string out;
  int jobs = 0;     ///< 0: one per core
  int threads = 0;  ///< per task; 0: the manifest's
};

/// "solved in 0.41 s", from the task's task.json.
std::string taskOutcome(const std::string& dir, long long index) {
  const nlohmann::json j = readTaskRecord(dir, index);
  if (j.is_null())
    return "complete";
  return fmt::format("{} in {:.2f} s", j.value("status", "?"), j.value("seconds", 0.0));
}

std::vector<std::string> taskCommand(const std::string& exe, const SweepRunOptions& o,
                                     long long index) {
  std::vector<std::string> argv = {
      exe, "sweep", "task", o.manifest, "--index", std::to_string(index), "--out", o.out};
  if (o.threads > 0) {
    argv.push_back("--threads");
    argv.push_back(std::to_string(o.threads));
  }
  return argv;
}

/// The tasks still to run, started `jobs` at a time; one line as each ends. Ctrl-C (which the
/// tasks get too) or SIGTERM (passed on to them) stops it: running tasks keep nothing partial.
/// Returns how many tasks could not run, or -1 when it could not start one.
int runTasks(const CheckedSweep& sweep, const SweepRunOptions& o, int jobs) {
  const SweepManifest& m = sweep.manifest;
  std::vector<long long> pending;
  for (long long i = 0; i < m.taskCount(); ++i) {
    if (!sweepTaskComplete(o.out, i))
      pending.push_back(i);
  }
  fmt::print("sweep {}: {} tasks, {} complete already; running {} on {} process(es), logs in {}\n",
             m.name, m.taskCount(), m.taskCount() - static_cast<long long>(pending.size()),
             pending.size(), jobs, (fs::path(o.out) / "logs").string());
  std::fflush(stdout);
  const std::string exe = selfExecutable();
  std::error_code ec;
  fs::create_directories(fs::path(o.out) / "logs", ec);
  const InterruptScope interrupt;
  std::map<pid_t, long long> running;
  size_t next = 0, finished = 0;
  int failed = 0;
  bool passed_on = false;
  while (running.size() > 0 || (next < pending.size() && !InterruptScope::raised())) {
    while (!InterruptScope::raised() && running.size() < static_cast<size_t>(jobs) &&
           next < pending.size()) {
      const long long index = pending[next++];
      const std::string log =
          (fs::path(o.out) / "logs" / ("task-" + std::to_string(index) + ".out")).string();
      Result<pid_t> pid = startProgram(taskCommand(exe, o, index), log);
      if (!pid) {
        fmt::print(stderr, "defvol: {}\n", pid.error().message);
        return -1;
      }
      running[pid.value()] = index;
    }
    if (InterruptScope::raised() && !passed_on) {
      for (const auto& [pid, index] : running)
        kill(pid, SIGTERM);
      passed_on = true;
    }
    int status = 0;
    const pid_t done = waitpid(-1, &status, WNOHANG);
    if (done <= 0) {
      usleep(20'000);
      continue;
    }
    const auto it = running.find(done);
    if (it == running.end())
      continue;
    const long long index = it->second;
    running.erase(it);
    ++finished;
    const int code = exitCode(status);
    failed += code != 0;
    const SweepTask t = sweepTask(m, index);
    fmt::print("[{:>{}}/{}] task {} ({} {} seed {}): {}\n", finished,
               std::to_string(pending.size()).size(), pending.size(), index,
               sweep.names[static_cast<size_t>(t.scenario)],
               m.settings[static_cast<size_t>(t.setting)].name, t.seed,
               code == 0 ? taskOutcome(o.out, index)
                         : fmt::format("no result (exit {}); see {}/logs/task-{}.out", code, o.out,
                                       index));
    std::fflush(stdout);
  }
  return failed;
}

int runSweepRun(const SweepRunOptions& o) {
  Result<CheckedSweep> checked = loadSweepChecked(o.manifest);
  if (!checked)
    return badInput(checked.error().message);
  const SweepManifest& m = checked.value().manifest;
  if (auto ok = claimSweepFolder(o.out, m); !ok)
    return badInput(ok.error().message);
  const int jobs = o.jobs > 0 ? o.jobs : threadCount(0);
  const Stopwatch watch;
  const int failed = runTasks(checked.value(), o, jobs);
  if (failed < 0)
    return 2;
  fmt::print("ran in {:.1f} s\n", watch.seconds());
  std::fflush(stdout);
  if (InterruptScope::raised()) {
    fmt::print(stderr,
               "defvol: interrupted: the tasks complete so far are kept; run the same command "
               "again to do the rest\n");
    return 1;
  }
  return mergeAndPrint(o.out);
}

}  // namespace

Runner addSweepRunCommand(CLI::App& sweep) {
  auto opts = std::make_shared<SweepRunOptions>();
  CLI::App* cmd = sweep.add_subcommand(
      "run",
      "Run the sweep's tasks on this machine, N `defvol sweep task` processes at a time (tasks "
      "already complete in DIR are skipped, so it resumes), then merge. Exit 0 when every task "
      "has a result, 1 when some have none.");
  cmd->add_option("manifest", opts->manifest, "the sweep manifest (YAML)")->required();
  cmd->add_option("--out", opts->out, "the sweep folder")->required();
  cmd->add_option("--jobs", opts->jobs, "tasks at a time (default: one per core)")
      ->check(CLI::Range(1, 1024));
  cmd->add_option("--threads", opts->threads,
                  "edge-checking threads per task (default: the manifest's, 1 unless set)")
      ->check(CLI::Range(1, 256));
  return [opts]() -> int { return runSweepRun(*opts); };
}

}  // namespace defvol::app
