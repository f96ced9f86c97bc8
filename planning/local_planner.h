#pragma once
// The paper's local planner (§3), made continuous: the rigid transform and the constraint are
// interpolated together, and at each step the shape is minimized from the previous step's shape
// (continuation), placed, and checked. Steps adapt so that no mass moves more than
// PlanningContext::stepBound() (resolution × the smallest spacing across the section) between
// consecutive states:
// a step that moves a mass further is halved and retried; if it still jumps when the step is a
// thousandth of the first, the shape snaps through to another equilibrium and the edge fails.
// Arriving at another shape than the end node's (by more than the step bound) also fails.
#include <vector>

#include "planning/planning_context.h"

namespace defvol {

struct LocalPlan {
  Fault rejection = Fault::kNone;  ///< kNone: valid all the way
  /// The accepted interpolation parameters, increasing, ending at `reached` (1 when valid).
  std::vector<double> steps;
  double reached = 0.0;
  Deformation last;  ///< the shape at `reached` (the start shape when no step was accepted)
  double max_energy = 0.0;
  bool valid() const { return rejection == Fault::kNone; }
};

/// Does the blend (1−t)·shape_a + t·shape_b, placed at the pose interpolated to t, overlap an
/// obstacle (with no margin) at t = 1/2, 1/4, 3/4, 1/8, …, 7/8? The blend is not an equilibrium,
/// so this only predicts the continuation: it is a cheap filter, seven collision checks against
/// the tens of minimizations a colliding edge costs before its collision is found. On the
/// suite's free scenes it predicts about 60 % of the colliding edges and turns down under 1 %
/// of the valid ones (an edge it turns down is only missing from the roadmap, never wrong).
///   shape_a, shape_b  #N by 3, the end nodes' shapes
bool blendCollides(PlanningContext& ctx, const Configuration& a, const Positions& shape_a,
                   const Configuration& b, const Positions& shape_b);

/// Plans from (a, shape_a) towards b.
///   shape_a  #N by 3, a's equilibrium shape
///   shape_b  b's node shape to arrive at, or nullptr when b is not a node; with
///            settings().blend_probe the motion is first probed by blendCollides()
LocalPlan planLocally(PlanningContext& ctx, const Configuration& a, const Deformation& shape_a,
                      const Configuration& b, const Positions* shape_b);

/// One state of a dense path: its configuration, energy, and shape in face A's frame.
struct PathState {
  Configuration configuration;
  double energy = 0.0;
  Positions shape;  ///< #N by 3, face A's frame
};

/// Recomputes the states of a planned motion at its accepted steps: the same solves from the
/// same shapes, so the same states, bit for bit. The first state is a itself.
std::vector<PathState> replayLocally(PlanningContext& ctx, const Configuration& a,
                                     const Deformation& shape_a, const Configuration& b,
                                     const std::vector<double>& steps);

/// Largest distance any mass moves between (X at pose P) and (Y at pose Q) [m].
///   X, Y  #N by 3
double maxMassMotion(const Positions& X, const Eigen::Isometry3d& P, const Positions& Y,
                     const Eigen::Isometry3d& Q);

}  // namespace defvol
