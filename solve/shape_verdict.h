#pragma once
// Is a minimized shape one the object may rest in, and if not, why. The one verdict every judge
// uses — the planner's nodes and edges, `check`, `minimize`, the start's and goal's messages — and
// the one place its reasons are worded. Placement among obstacles is judged apart
// (configuration_check.h), since a shape is valid or not wherever it is put.
#include <optional>
#include <string>
#include <vector>

#include "solve/shape_checks.h"
#include "solve/shape_solver.h"

namespace defvol {

/// What is wrong with a shape, in the order the planner counts it (its first fault).
enum class ShapeFault {
  kNone,
  kUnstable,          ///< a saddle, not an equilibrium a real object stays in
  kNotConverged,      ///< the minimizer hit its cap or could not descend
  kLimits,            ///< strain or curvature beyond the elastic limits
  kInverted,          ///< a cell turned inside out
  kSelfIntersection,  ///< cells that share no mass touch
};

/// The stability decided from the exact reduced Hessian (equilibrium_check.h), when it was.
struct StabilityCheck {
  bool stable = false;
  double min_eigenvalue = 0.0;  ///< [N/m]; NaN when not computed
};

struct ShapeVerdict {
  ShapeFault fault = ShapeFault::kNone;  ///< the first fault
  std::vector<std::string> reasons;      ///< every fault, one phrase each, in the same order
  bool valid() const { return fault == ShapeFault::kNone; }
};

/// status     the solve's outcome
/// shape      the shape's checks, or nullptr when they were not made (a solve that did not
///            converge is judged on its status alone: its positions are not an equilibrium)
/// stability  the Hessian's answer when checked (the solver's own kUnstable counts either way)
ShapeVerdict judgeShape(SolveStatus status, const ShapeReport* shape, const ShapeLimits& limits,
                        const std::optional<StabilityCheck>& stability = std::nullopt);

}  // namespace defvol
