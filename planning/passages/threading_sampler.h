#pragma once
// Passages for an anchored object: face B led along its threading route (threading_route.h),
// over and under what the goal's shape goes over and under, as rows of states a small motion
// apart, each reached from the one before by the roadmap's own edge check — the cable's
// equilibrium follows B through the openings on one branch, and passing them is one family of
// edges. B's axis turns from the start's to the route's way through its first opening, follows
// the route to its last, and turns to the goal's.
// - Rows start at the start and at the goal in turn: the first of each follows the route as it
//   is, later ones lean off it (B's axis tilted, B moved aside, by a random amount that vanishes
//   at the route's ends), and half of them go on from the frontier (the furthest state a row
//   from the same end reached), leaning a little otherwise: the attempts go where it is stuck.
// - A row is steered: where the cable's own shape strays into an obstacle (it knows nothing of
//   the post it is drawn round), a few small changes to the lean are tried there, and the row
//   goes on with the first that is free; where none is, the row ends.
#include <ompl/util/RandomNumbers.h>

#include <array>
#include <cstdint>
#include <functional>
#include <optional>
#include <vector>

#include "planning/passages/passage_run.h"
#include "planning/passages/threading_route.h"
#include "planning/planning_context.h"
#include "planning/planning_stats.h"

namespace defvol {

/// Checks the motion from a to b as the roadmap checks its edges and keeps it in the plan's
/// records (ContinuationMotionValidator::check, then keep): whether it is valid. Where b was no
/// node, its shape is then the one the motion reached.
using EdgeCheck = std::function<bool(const Configuration& a, const Configuration& b)>;

class ThreadingSampler {
 public:
  /// ctx and counts outlive the sampler; an anchored problem. Each row's states are reached by
  /// `check` from the one before, so its runs' edges are the roadmap's own (edges_checked).
  ThreadingSampler(PlanningContext& ctx, PassageCounts& counts, std::uint32_t seed,
                   EdgeCheck check);

  /// The next row along the route, from its first state to the last reached before it broke
  /// (edges_checked), or none (no route, or nothing reached). Each state's constraint is a
  /// node's, its shape the one its motion from the state before reached.
  std::vector<PassageRun> next();

  /// The free state a fraction f in (0, 1) of the way from run.states[k]'s constraint to
  /// run.states[k + 1]'s, reached from run.states[k] by the roadmap's check, or nullopt.
  std::optional<Configuration> between(const PassageRun& run, std::size_t k, double f);

 private:
  /// How a row leaves the route: B's axis turned by the rotation vector `tilt` [rad] and B moved
  /// by `offset` [m], both scaled by sin(π s / length) along the route.
  struct Lean {
    Eigen::Vector3d tilt = Eigen::Vector3d::Zero();
    Eigen::Vector3d offset = Eigen::Vector3d::Zero();
  };
  /// The constraint at the route's arc length s, leaning so (in face A's frame).
  PipeConstraint at(const Lean& lean, double s) const;
  /// B's outward axis at s on the route itself [world].
  Eigen::Vector3d axisAt(double s) const;
  /// A random lean: tilts of spread `tilt` [rad], offsets of `offset` [m] about each axis.
  Lean drawLean(double tilt, double offset);
  /// `lean` changed by a random step of half a row's spread (a steer).
  Lean nudged(const Lean& lean);
  /// The row's state at s, leaning so or steered round what is in the way, appended to the run
  /// when free (then `lean` is the lean it was reached with).
  bool reach(Lean& lean, double s, PassageRun& run);
  /// Is `to` reached free from the run's last state by the roadmap's own check (its shape then
  /// the one the motion reached)? Marks it a node's.
  bool advance(PassageRun& run, const Configuration& to);

  PlanningContext& ctx_;
  PassageCounts& counts_;
  EdgeCheck check_;
  ompl::RNG rng_;
  bool searched_ = false;
  std::optional<ThreadingRoute> route_;
  double first_narrow_ = 0.0, last_narrow_ = 0.0;  ///< arc lengths of its first and last opening
  Eigen::Vector3d start_axis_, goal_axis_;         ///< B's outward axes at the ends [world]
  long rows_ = 0;
  /// Per direction (from the start, from the goal): the furthest state a row from that end
  /// reached unbroken, its arc length and the lean it was reached with.
  struct Frontier {
    bool set = false;
    Configuration state;
    double s = 0.0;
    Lean lean;
  };
  std::array<Frontier, 2> frontier_;
  int patience_ = 0;  ///< rounds the next row waits after one that moved no frontier on
  int wait_ = 0;      ///< rounds left to wait
};

}  // namespace defvol
