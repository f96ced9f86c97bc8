#pragma once
// The CLI verbs. Each registers its subcommand and returns the process exit code when run:
// 0 success, 1 a well-formed request whose answer is "no" (not converged, invalid shape), 2 bad
// input.

#include <CLI/CLI.hpp>
#include <functional>
#include <string>

#include "app/option_checks.h"
#include "core/thread_count.h"
#include "scenario/scenario_loader.h"

namespace defvol::app {

using Runner = std::function<int()>;

Runner addMinimizeCommand(CLI::App& parent);
Runner addCheckCommand(CLI::App& parent);
Runner addPlanCommand(CLI::App& parent);
Runner addBenchMinimizeCommand(CLI::App& bench);
Runner addBenchPlanCommand(CLI::App& bench);
Runner addBenchSuiteCommand(CLI::App& bench);
Runner addBenchFidelityCommand(CLI::App& bench);
Runner addRenderCommand(CLI::App& parent);
Runner addRunCommand(CLI::App& parent);
Runner addFiguresCommand(CLI::App& parent);
Runner addCompareCommand(CLI::App& parent);
Runner addBenchRenderCommand(CLI::App& bench);
Runner addSweepListCommand(CLI::App& sweep);
Runner addSweepTaskCommand(CLI::App& sweep);
Runner addSweepMergeCommand(CLI::App& sweep);
Runner addSweepRunCommand(CLI::App& sweep);
Runner addSweepSlurmCommand(CLI::App& sweep);
Runner addSweepK8sCommand(CLI::App& sweep);

/// One line on stderr, "defvol: error: ...", and the exit code for bad input.
int badInput(const std::string& message);

/// A scenario, with a line on stderr before and after each mesh that takes long to read.
Result<Scenario> loadScenarioShowingProgress(const std::string& path);

/// `--threads N` for the planning commands: threads checking roadmap edges. `threads` starts
/// at 0, which threadCount() (core/thread_count.h) turns into every core; the plan does not
/// depend on it.
void addThreadsOption(CLI::App& cmd, int& threads);

}  // namespace defvol::app
