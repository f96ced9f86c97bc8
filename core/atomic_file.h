#pragma once
// Every file defvol writes (JSON, logs, PNGs) appears whole or not at all: the bytes go to a
// temporary file beside the target, are flushed to the disk (fsync), and the temporary is renamed
// over the target, so a reader never sees a partial file and a failure, a full disk or a crash
// leaves the previous file (or none), never a truncated one.
#include <string>
#include <string_view>

#include "core/result.h"

namespace defvol {

/// Writes `bytes` to `path` whole, creating the parent folders. The error names the file and the
/// system's reason.
Status writeFileAtomically(const std::string& path, std::string_view bytes);

/// Makes SIGINT, SIGTERM and SIGHUP remove the temporary file being written before the process
/// dies of them (verbs that stop cleanly on a signal install their own handler meanwhile).
void removeTemporariesOnSignals();

}  // namespace defvol
