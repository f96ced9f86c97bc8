// defvol: quasi-static path planning for deformable volumes. The CLI is a thin layer over the
// libraries; each verb lives in its own file.

#include <fmt/core.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <exception>
#include <new>
#include <thread>
#include <utility>
#include <vector>

#include "app/commands.h"
#include "core/atomic_file.h"

namespace defvol::app {

int badInput(const std::string& message) {
  fmt::print(stderr, "defvol: error: {}\n", message);
  return 2;
}

Result<Scenario> loadScenarioShowingProgress(const std::string& path) {
  return loadScenario(path, [](const std::string& line) {
    fmt::print(stderr, "{}\n", line);
    std::fflush(stderr);
  });
}

void addThreadsOption(CLI::App& cmd, int& threads) {
  cmd.add_option("--threads", threads,
                 "threads checking roadmap edges (default: every core); the path is the same "
                 "for any number")
      ->check(CLI::Range(1, 256));
}

/// Whether everything printed reached standard output; a full disk or a closed pipe is an error
/// to say (a result the caller never got is not a success).
bool stdoutWritten() {
  // A flush that already failed (std::endl flushes: CLI11's --version) left its reason in errno.
  const bool failed_before = std::ferror(stdout) != 0;
  const int reason_before = errno;
  errno = 0;
  if (std::fflush(stdout) == 0 && !std::ferror(stdout))
    return true;
  const int why = errno != 0 ? errno : failed_before ? reason_before : 0;
  badInput(std::string("cannot write to standard output: ") +
           (why != 0 ? std::strerror(why) : "write error") +
           "; send it to a file or a device with room");
  return false;
}

/// Help and the version, printed by CLI11 on std::cout, are output like any other: a user who
/// asked for them and got nothing must hear why.
int helpWritten(int code) {
  // std::cout is synchronised with stdio: its text is in stdout's buffer, flushed here, so the
  // write error and its errno are seen once, by stdoutWritten.
  return stdoutWritten() ? code : 2;
}

/// Every verb runs inside this boundary. Bad input is refused with its own message before any
/// work; an exception that still escapes a verb is a defect, and it ends in one line on stderr and
/// exit 2, never in an abort. Nothing half-written is left: every file is written atomically.
int guarded(const Runner& verb) {
  try {
    const int code = verb();
    return stdoutWritten() ? code : 2;
  } catch (const std::bad_alloc&) {
    return badInput(
        "out of memory: the input asks for more than this machine has; make it smaller");
  } catch (const std::exception& e) {
    return badInput(std::string("internal error: ") + e.what() +
                    " (a defect of defvol: please report it with the command line and its input)");
  }
}

}  // namespace defvol::app

int main(int argc, char** argv) {
  using namespace defvol::app;
  defvol::removeTemporariesOnSignals();
  CLI::App app{"defvol: plans quasi-static paths for deformable volumes (pipes, cables, plates)"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "defvol 0.1.0");

  const Runner minimize = addMinimizeCommand(app);
  const Runner check = addCheckCommand(app);
  const Runner run = addRunCommand(app);
  const Runner plan = addPlanCommand(app);
  const Runner render = addRenderCommand(app);
  const Runner figures = addFiguresCommand(app);
  const Runner compare = addCompareCommand(app);
  CLI::App* bench = app.add_subcommand("bench", "Benchmarks, measured in one run");
  bench->require_subcommand(1);
  const Runner bench_minimize = addBenchMinimizeCommand(*bench);
  const Runner bench_plan = addBenchPlanCommand(*bench);
  const Runner bench_suite = addBenchSuiteCommand(*bench);
  const Runner bench_render = addBenchRenderCommand(*bench);
  const Runner bench_fidelity = addBenchFidelityCommand(*bench);
  CLI::App* sweep = app.add_subcommand(
      "sweep",
      "Many plans — scenarios x settings x seeds — here, on Slurm or on Kubernetes, merged "
      "into OMPL benchmark logs (docs/sweeps.md)");
  sweep->require_subcommand(1);
  const std::vector<std::pair<std::string, Runner>> sweep_verbs = {
      {"list", addSweepListCommand(*sweep)},   {"task", addSweepTaskCommand(*sweep)},
      {"merge", addSweepMergeCommand(*sweep)}, {"run", addSweepRunCommand(*sweep)},
      {"slurm", addSweepSlurmCommand(*sweep)}, {"k8s", addSweepK8sCommand(*sweep)}};

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return helpWritten(app.exit(e));
  } catch (const CLI::CallForAllHelp& e) {
    return helpWritten(app.exit(e));
  } catch (const CLI::CallForVersion& e) {
    return helpWritten(app.exit(e));
  } catch (const CLI::ParseError& e) {
    std::string msg = e.what();
    return badInput(msg + " (run with --help for usage)");
  }
  if (app.got_subcommand("minimize"))
    return guarded(minimize);
  if (app.got_subcommand("check"))
    return guarded(check);
  if (app.got_subcommand("plan"))
    return guarded(plan);
  if (app.got_subcommand("run"))
    return guarded(run);
  if (app.got_subcommand("render"))
    return guarded(render);
  if (app.got_subcommand("figures"))
    return guarded(figures);
  if (app.got_subcommand("compare"))
    return guarded(compare);
  if (bench->got_subcommand("minimize"))
    return guarded(bench_minimize);
  if (bench->got_subcommand("plan"))
    return guarded(bench_plan);
  if (bench->got_subcommand("suite"))
    return guarded(bench_suite);
  if (bench->got_subcommand("render"))
    return guarded(bench_render);
  if (bench->got_subcommand("fidelity"))
    return guarded(bench_fidelity);
  for (const auto& [name, verb] : sweep_verbs) {
    if (sweep->got_subcommand(name))
      return guarded(verb);
  }
  return badInput("no command given (run with --help)");
}
