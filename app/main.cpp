// defvol: quasi-static path planning for deformable volumes. The CLI is a thin layer over the
// libraries; each verb lives in its own file.

#include <fmt/core.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <thread>

#include "app/commands.h"

namespace defvol::app {

int badInput(const std::string& message) {
  fmt::print(stderr, "defvol: error: {}\n", message);
  return 2;
}

void addThreadsOption(CLI::App& cmd, int& threads) {
  cmd.add_option("--threads", threads,
                 "threads checking roadmap edges (default: every core); the path is the same "
                 "for any number")
      ->check(CLI::Range(1, 256));
}

int threadCount(int threads) {
  return threads > 0 ? threads : std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
}

}  // namespace defvol::app

int main(int argc, char** argv) {
  using namespace defvol::app;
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

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::string msg = e.what();
    return badInput(msg + " (run with --help for usage)");
  }
  if (app.got_subcommand("minimize"))
    return minimize();
  if (app.got_subcommand("check"))
    return check();
  if (app.got_subcommand("plan"))
    return plan();
  if (app.got_subcommand("run"))
    return run();
  if (app.got_subcommand("render"))
    return render();
  if (app.got_subcommand("figures"))
    return figures();
  if (app.got_subcommand("compare"))
    return compare();
  if (bench->got_subcommand("minimize"))
    return bench_minimize();
  if (bench->got_subcommand("plan"))
    return bench_plan();
  if (bench->got_subcommand("suite"))
    return bench_suite();
  if (bench->got_subcommand("render"))
    return bench_render();
  return badInput("no command given (run with --help)");
}
