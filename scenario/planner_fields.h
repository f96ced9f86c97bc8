#pragma once
// The `planner:` block of a scenario, also the planner overrides of a sweep's settings
// (scenario/sweep_manifest.h): one reader, so both accept the same keys with the same ranges and
// messages (scenarios/README.md lists them).
#include "planning/configuration.h"
#include "scenario/yaml_fields.h"

namespace defvol::yaml {

/// Sets in p the keys the mapping holds, leaving the others as they were; an unknown key, a
/// wrong type or a value out of range is a YamlError at its file:line:column.
void readPlanner(const Field& field, PlannerSettings& p);

}  // namespace defvol::yaml
