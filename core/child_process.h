#pragma once
// Work that may crash on hostile input, run in a child process: a third-party parser that
// dereferences null on a malformed file (assimp 5.2 does, on a COLLADA float_array shorter than its
// accessor) ends the child, and the parent gets an error to report instead of dying. It forks: a
// thread of the parent that holds a lock the child needs would leave the child waiting (glibc
// resets malloc's), so defvol loads its scenarios before it starts planning or drawing threads.
#include <functional>
#include <string>

#include "core/result.h"

namespace defvol {

/// Runs `work` in a forked child and returns the bytes it returned. An Error when the child could
/// not be started or did not finish: killed by a signal (the message names it) or exited early.
Result<std::string> runInChildProcess(const std::function<std::string()>& work);

}  // namespace defvol
