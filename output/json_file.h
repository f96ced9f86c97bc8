#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "core/result.h"

namespace defvol {

/// j as defvol writes it: one-space indents, doubles that read back exactly, a final newline.
std::string jsonText(const nlohmann::json& j);

/// Writes jsonText(j) to path whole: into a temporary file beside it, then renamed over it, so a
/// reader never sees a partial file and a failure leaves no file behind.
Status writeJsonFile(const std::string& path, const nlohmann::json& j);

/// The same for any text (the benchmark log).
Status writeTextFile(const std::string& path, const std::string& text);

}  // namespace defvol
