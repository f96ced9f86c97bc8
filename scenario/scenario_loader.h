#pragma once
// Scenario files (YAML, docs/formats.md): the one place that knows their syntax.
// scenarios/README.md documents every key; the shipped scenarios are worked examples.
//
// Every error is one message "file:line:column: key.path: what is wrong; expected what", for
// unknown keys (with the nearest valid key suggested), duplicate keys, wrong types, values out
// of range, missing or unreadable meshes, and a start or goal outside the bounds. Nothing is
// written and nothing is kept of a file that fails.
#include <cstdint>
#include <functional>
#include <string>

#include "core/result.h"
#include "scenario/scenario.h"

namespace defvol {

/// The largest scenario file read (the shipped ones are a few kB).
constexpr std::uintmax_t kMaxScenarioBytes = 16u << 20;

/// Told before and after each mesh file of at least kLongMeshBytes is read (a million triangles
/// take seconds): one line of what is being read, then what was read and how long it took.
using LoadProgress = std::function<void(const std::string& line)>;
constexpr std::uintmax_t kLongMeshBytes = 8u << 20;

/// Reads, validates and resolves a scenario file (mesh paths relative to the file's folder).
Result<Scenario> loadScenario(const std::string& path, const LoadProgress& progress = {});

/// The same from text in memory; `path` names it in messages and anchors relative mesh paths.
Result<Scenario> parseScenario(const std::string& text, const std::string& path,
                               const LoadProgress& progress = {});

}  // namespace defvol
