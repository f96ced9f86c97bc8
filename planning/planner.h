#pragma once
// The quasi-static planner (paper §3; README "Planning"): a roadmap of equilibrium
// configurations built by OMPL's PRM over our sampler, validity checker and continuation local
// planner; the path out dense, every local-planner step with its shape; then shortcut smoothing
// that keeps every edge valid and lowers both length and the largest energy along the path.
#include <atomic>
#include <functional>
#include <string>
#include <vector>

#include "planning/local_planner.h"
#include "planning/planning_context.h"

namespace defvol {

/// kFailedCheck: the path found broke a promise of the planner (a bug; said in the message).
enum class PlanStatus { kSolved, kNoPath, kInterrupted, kInvalidStart, kInvalidGoal, kFailedCheck };
const char* toString(PlanStatus s);

struct PlanProgress {
  unsigned long nodes = 0, edges = 0, components = 0;
  double elapsed = 0.0;
  double closest = 0.0;  ///< distance from the goal to the start's component (0 once solved)
};

struct PlanCallbacks {
  std::function<void(const PlanProgress&)> progress;  ///< after every round
  const std::atomic<bool>* stop = nullptr;            ///< set (e.g. by Ctrl-C) to stop early
};

/// The wall time of each phase of a plan [s], each timed on its own: they add up to the total
/// but for the few steps between them. (The minimization and collision times in the stats are
/// work summed over the threads, spread over the phases.)
struct PhaseTimes {
  double start_and_goal = 0.0;  ///< minimizing and placing the start and the goal
  double setup = 0.0;   ///< OMPL's problem, the corridor search (stats.corridor.seconds), threads
  double search = 0.0;  ///< the roadmap (or OMPL's planner), until a path or the stop
  double smoothing = 0.0;   ///< shortcuts
  double dense_path = 0.0;  ///< every step replayed, the path measured and checked
};

struct PlanReport {
  PlanStatus status = PlanStatus::kNoPath;
  std::string message;   ///< for the invalid start or goal: which and why
  double seconds = 0.0;  ///< the whole plan, wall time
  PhaseTimes phases;
  PlanningStats stats;
  unsigned long nodes = 0, edges = 0, components = 0;
  // The path (when solved)
  int waypoints_before_smoothing = 0, waypoints = 0;
  double length_before_smoothing = 0.0, length = 0.0;  ///< state-space distance
  double max_energy_before_smoothing = 0.0, max_energy = 0.0;
  /// Over the dense path [m], at most 0.25 (the measuring cap); an anchored object's base left
  /// out (PlanningProblem::anchor_base).
  double min_clearance = 0.0;
  /// A lower bound of the clearance between consecutive states (path_measures.h) [m].
  double min_clearance_between = 0.0;
  std::vector<double> clearance_by_obstacle;  ///< per obstacle, over the dense path [m]
  std::vector<bool> anchor_base;              ///< per obstacle (PlanningProblem::anchor_base)
  double max_step = 0.0;    ///< largest mass motion between consecutive states [m]
  double step_bound = 0.0;  ///< the largest allowed [m]
};

struct PlanResult {
  PlanReport report;
  std::vector<Configuration> waypoints;  ///< roadmap nodes along the path, after smoothing
  std::vector<PathState> path;           ///< dense: every local-planner step
};

///   world  holds the obstacles (the planner gives it the lattice)
PlanResult plan(const PlanningProblem& problem, CollisionWorld& world,
                const PlannerSettings& settings, const PlanCallbacks& callbacks = {});

/// Why a configuration is not a valid start or goal, or "" when it is.
std::string configurationProblem(PlanningContext& ctx, const Configuration& c);

}  // namespace defvol
