#pragma once
// path.json, the dense path of a solved plan (docs/formats.md): its writer and its reader side by
// side, one schema. Every dense state with its constraint (metres, degrees), face A's pose
// (position, quaternion w x y z), energy and mass positions (#N rows [x, y, z] in the world); no
// timings, so the same scenario and seed give the same bytes at any thread count.
#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>

#include "core/result.h"
#include "output/dense_path.h"
#include "planning/planner.h"
#include "scenario/scenario.h"

namespace defvol {

/// path.json's content: scenario (its name), scenario_file (absolute), seed, lattice, spacing,
/// anchored, step bound, waypoints and states.
nlohmann::json pathJson(const Scenario& scenario, const PlannerSettings& settings,
                        const PlanResult& result);

/// pathJson written whole to `path`.
Status writePathFile(const std::string& path, const Scenario& scenario,
                     const PlannerSettings& settings, const PlanResult& result);

/// The largest path.json read: a 1 GB file holds about 5 million masses' states (a path of 30 000
/// states of the 63×3×3 cable).
constexpr std::uintmax_t kMaxPathFileBytes = 1u << 30;

/// Reads and checks path.json: every error names the file, the state and the key, and what a
/// valid file holds ("run defvol plan to make one").
Result<DensePath> readPathFile(const std::string& path);

/// One configuration as path.json writes it: constraint {x, y, z, theta, phi} (metres, degrees),
/// position, quaternion [w, x, y, z].
nlohmann::json configurationJson(const Configuration& c);

}  // namespace defvol
