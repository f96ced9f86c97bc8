#pragma once
// Every file defvol reads whole (scenarios, path.json files, PNGs) comes through here, so that a
// path that is not a regular file — a directory, a FIFO, a device such as /dev/zero, a socket, a
// dangling symlink or a loop — gets one message naming the path and what it is (never a hang on a
// FIFO or an endless read), and a file over its size cap is refused before it is read.
#include <cstdint>
#include <string>
#include <string_view>

#include "core/result.h"

namespace defvol {

/// What `path` is when it exists and is not a regular file ("a directory", "a FIFO (named
/// pipe)", "a character device", ...), or "" (a regular file, or nothing there).
std::string notARegularFile(const std::string& path);

/// Why `path` cannot be read as an input file, or Ok: it must resolve to an existing regular
/// file. `what` names the file's role in the message ("scenario file", "path.json").
Status checkInputFile(const std::string& path, std::string_view what);

/// The whole contents of the regular file `path`, at most `max_bytes` of them (also when the file
/// grows while it is read). The error names the file, its role and the reason.
Result<std::string> readInputFile(const std::string& path, std::string_view what,
                                  std::uintmax_t max_bytes);

}  // namespace defvol
