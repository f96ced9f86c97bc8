#pragma once
// What `defvol plan` writes: path.json (the dense path) and report.json (how it went). The
// path's format is read back by the renderer; DESIGN.md "Outputs".
#include <nlohmann/json.hpp>

#include "planning/planner.h"
#include "scenario/scenario.h"

namespace defvol {

/// The scenario as a planning problem.
PlanningProblem planningProblem(const Scenario& scenario);

/// path.json: scenario (its name), scenario_file (absolute), seed, lattice, step bound, waypoints,
/// and every dense state with its constraint (metres, degrees), pose (position, quaternion w x y
/// z), energy and positions
/// (#N rows [x, y, z] in the world). No timings, so the same seed gives the same bytes.
nlohmann::json pathJson(const Scenario& scenario, const PlannerSettings& settings,
                        const PlanResult& result);

/// report.json: status, settings, times, roadmap and edge counts by rejection, path metrics.
nlohmann::json reportJson(const Scenario& scenario, const PlannerSettings& settings,
                          const PlanResult& result);

nlohmann::json configurationJson(const Configuration& c);

}  // namespace defvol
