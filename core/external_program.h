#pragma once
// Finding and calling the optional programs defvol hands work to (ffmpeg for MP4, CalculiX for the
// fidelity reference): they are used when installed and their absence is said, never an error.

#include <string>

namespace defvol {

/// The full path of an executable file named `name` in a directory of PATH, or "".
std::string findOnPath(const std::string& name);

/// s in single quotes for /bin/sh, embedded single quotes escaped: one word whatever it holds.
std::string shellQuote(const std::string& s);

}  // namespace defvol
