#pragma once
// Starting other programs without a shell, the one way defvol does: `sweep run` starts `defvol
// sweep task` processes, `sweep slurm` calls sbatch and reads the job id it prints, `run` and
// `render` call ffmpeg, `bench fidelity` calls CalculiX. The arguments go to the program as they
// are (no quoting, no word splitting, no PATH lookup surprises for names with a '/').
#include <sys/types.h>

#include <string>
#include <vector>

#include "core/result.h"

namespace defvol {

struct ProgramOutput {
  int exit_code = -1;  ///< the program's status, or 128 + the signal that ended it
  std::string out;     ///< what it wrote on stdout
  std::string err;     ///< what it wrote on stderr
};

/// Runs argv[0] (looked up on PATH when it has no '/') with argv's arguments and stdin from
/// /dev/null, in `directory` when one is given, waits for it and returns its output. An Error
/// only when it could not be started.
Result<ProgramOutput> runProgram(const std::vector<std::string>& argv,
                                 const std::string& directory = "");

/// Starts argv[0] with stdout and stderr appended to `log` (created), stdin from /dev/null, and
/// returns its pid without waiting.
Result<pid_t> startProgram(const std::vector<std::string>& argv, const std::string& log);

/// The exit code of a status from waitpid: its exit status, or 128 + the signal that ended it.
int exitCode(int wait_status);

/// This program's own executable, as the kernel knows it (/proc/self/exe), or "".
std::string selfExecutable();

}  // namespace defvol
