#pragma once
// Is a configuration one the object may rest in, and if not, why: the one verdict every judge
// uses — the planner's nodes and edges, `check`, `minimize`, the re-check of a path, the start's
// and goal's messages — with one list of faults and the one place their reasons are worded. The
// shape is judged here (judgeShape); its placement among obstacles adds kCollision
// (configuration_check.h); the planner's local planner adds the faults of a motion.
#include <optional>
#include <string>
#include <vector>

#include "solve/shape_checks.h"
#include "solve/shape_solver.h"

namespace defvol {

/// Why a shape, a placement or a motion is turned down: the first fault of a verdict.
enum class Fault {
  kNone,
  // The shape (judgeShape).
  kNotConverged,      ///< the minimizer hit its cap or could not descend
  kUnstable,          ///< a saddle, not an equilibrium a real object stays in
  kLimits,            ///< strain or curvature beyond the elastic limits
  kInverted,          ///< a cell turned inside out
  kSelfIntersection,  ///< cells that share no mass touch
  // Its placement (checkConfiguration, the planner's collision checks).
  kCollision,  ///< nearer to an obstacle than the clearance margin
  // A motion between two configurations (planning/local_planner.h).
  kSnapThrough,    ///< the shape jumps between steps, however small the step
  kOtherEndShape,  ///< continuation arrives at another equilibrium than the end node's
  kStopped,        ///< the planner's time ran out (or Ctrl-C) during the motion
  kBlendCollides,  ///< predicted: the blend of the end shapes overlaps an obstacle
  kOutOfBounds,    ///< face A's position leaves the bounds on the way (face B held, A swings)
};
constexpr int kFaultCount = 12;
/// The fault's name in reports ("not_converged", "collision", ...).
const char* toString(Fault fault);

/// The stability decided from the exact reduced Hessian (equilibrium_check.h), when it was.
struct StabilityCheck {
  bool stable = false;
  double min_eigenvalue = 0.0;  ///< [N/m]; NaN when not computed
};

struct Verdict {
  Fault fault = Fault::kNone;        ///< the first fault
  std::vector<std::string> reasons;  ///< every fault, one phrase each, in the same order
  bool valid() const { return fault == Fault::kNone; }
  /// Records a fault (the first one found stays the verdict's).
  void add(Fault f, std::string reason);
};

/// The shape's verdict: its solve, its checks and its stability. (The judges check in this order,
/// so the first fault is the one the planner counts: instability before non-convergence.)
/// status     the solve's outcome
/// shape      the shape's checks, or nullptr when they were not made (a solve that did not
///            converge is judged on its status alone: its positions are not an equilibrium)
/// stability  the Hessian's answer when checked (the solver's own kUnstable counts either way)
Verdict judgeShape(SolveStatus status, const ShapeReport* shape, const ShapeLimits& limits,
                   const std::optional<StabilityCheck>& stability = std::nullopt);

}  // namespace defvol
