#pragma once
// Planning a scenario and writing its outputs, shared by `defvol plan` and `defvol run`.
#include <string>

#include "planning/planner.h"
#include "scenario/scenario.h"

namespace defvol::app {

struct PlanRun {
  int exit_code = 2;  ///< 0 a path, 1 none (time limit, invalid start or goal, Ctrl-C), 2 bad input
  PlanResult result;
};

/// Plans from the scenario's start to its goal with these settings; writes DIR/report.json and,
/// when solved, DIR/path.json (each whole), and removes a stale path.json otherwise. On a terminal
/// a progress line runs on stderr; a summary goes to stdout. Ctrl-C stops the planner cleanly.
///   out  an existing folder
PlanRun planAndWrite(const Scenario& scenario, const PlannerSettings& settings,
                     const std::string& out);

}  // namespace defvol::app
