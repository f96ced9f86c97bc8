#pragma once
// `defvol minimize --json`'s content (docs/formats.md): the lattice, material, constraint, the
// solve and every check of one pipe shape. The Python module's minimize() reports the same keys.
#include <nlohmann/json.hpp>

#include "solve/pipe_minimization.h"

namespace defvol {

/// lattice, spacing, material, model (and law), constraint (metres, radians), solver, tolerance,
/// force_scale, status, iterations, saddle_escapes, seconds, energy, grad_norm, positions (#N
/// rows [x, y, z]), fixed, the checks (equilibrium_json.h), within_limits, valid, problems.
nlohmann::json minimizeJson(const Lattice& lattice, const PipeConstraint& constraint,
                            const SolverSettings& settings, const PipeMinimization& m);

}  // namespace defvol
