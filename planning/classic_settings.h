#pragma once
// The planner as it was before the scene suite (defvol 13c3fc9), the baseline of `bench plan
// --compare-classic`, `bench suite --classic` and a sweep setting's `classic: true`.
#include "planning/configuration.h"

namespace defvol {

/// s with the classic PRM's choices, to be run with the paper's spring model: K nearest only,
/// edges within components, one corridor for free objects, no rigid edges, no end shapes, no
/// face-B corridor, laying noise fixed, no query-end extension, one thread.
PlannerSettings classicSettings(PlannerSettings s);

}  // namespace defvol
