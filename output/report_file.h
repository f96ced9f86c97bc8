#pragma once
// report.json, how a plan went (docs/formats.md): status and message, the object, every setting,
// times, roadmap counts, edges by verdict, and the path's measures when solved.
#include <nlohmann/json.hpp>

#include "planning/planner.h"
#include "scenario/scenario.h"

namespace defvol {

nlohmann::json reportJson(const Scenario& scenario, const PlannerSettings& settings,
                          const PlanResult& result);

}  // namespace defvol
