#pragma once
// The CLI verbs. Each registers its subcommand and returns the process exit code when run:
// 0 success, 1 a well-formed request whose answer is "no" (not converged, invalid shape), 2 bad
// input.

#include <CLI/CLI.hpp>
#include <functional>

namespace defvol::app {

using Runner = std::function<int()>;

Runner addMinimizeCommand(CLI::App& parent);
Runner addCheckCommand(CLI::App& parent);
Runner addPlanCommand(CLI::App& parent);
Runner addBenchMinimizeCommand(CLI::App& bench);
Runner addBenchPlanCommand(CLI::App& bench);
Runner addBenchSuiteCommand(CLI::App& bench);
Runner addRenderCommand(CLI::App& parent);
Runner addRunCommand(CLI::App& parent);
Runner addFiguresCommand(CLI::App& parent);
Runner addCompareCommand(CLI::App& parent);
Runner addBenchRenderCommand(CLI::App& bench);

/// One line on stderr, "defvol: error: ...", and the exit code for bad input.
int badInput(const std::string& message);

/// `--threads N` for the planning commands: threads checking roadmap edges. `threads` starts
/// at 0, which threadCount() turns into every core; the plan does not depend on it.
void addThreadsOption(CLI::App& cmd, int& threads);
int threadCount(int threads);

}  // namespace defvol::app
