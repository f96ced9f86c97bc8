#pragma once
// A shape's checks as `check --json` and `minimize --json` both write them, under one set of keys.
#include <nlohmann/json.hpp>

#include "solve/equilibrium_check.h"

namespace defvol {

/// strain_max, curvature_max, stable, min_eigenvalue, inverted_cells, self_intersecting.
inline nlohmann::json equilibriumJson(const EquilibriumReport& eq) {
  return {{"strain_max", eq.shape.strain_max},
          {"curvature_max", eq.shape.curvature_max},
          {"stable", eq.stable},
          {"min_eigenvalue", eq.min_eigenvalue},
          {"inverted_cells", eq.shape.inverted_cells},
          {"self_intersecting", eq.shape.self_intersecting}};
}

}  // namespace defvol
