#pragma once
// The physics and geometry the OMPL glue asks about, in one place: equilibrium shapes (with the
// deformation cache), their validity, and where they collide. A context answers one query at a
// time, like the solver and the collision world it wraps; for parallel edge checks each worker
// thread has a sibling context (its own solver and world clone) sharing the node shapes. Every
// query is timed so that a report can split the time into minimization, collision and graph work.
#include <array>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "geometry/collision_world.h"
#include "planning/configuration.h"
#include "planning/planning_problem.h"
#include "planning/planning_stats.h"
#include "solve/shape_checks.h"
#include "solve/shape_solver.h"
#include "solve/verdict.h"

namespace defvol {

/// An equilibrium shape for one constraint, in face A's frame.
struct Deformation {
  Positions shape;  ///< #N by 3
  double energy = 0.0;
  Fault verdict = Fault::kNone;                  ///< kNone: a valid shape
  SolveStatus status = SolveStatus::kConverged;  ///< the minimization's, for messages
  bool valid() const { return verdict == Fault::kNone; }
};

class PlanningContext {
 public:
  /// The world holds the obstacles; the context gives it the lattice.
  PlanningContext(const Lattice& lattice, const PlanningProblem& problem, CollisionWorld& world,
                  const PlannerSettings& settings);
  /// A sibling for another thread: the same problem and node shapes (deformation(), known()),
  /// its own solver, work counts and stop condition, and `world` (a clone of parent's).
  PlanningContext(const PlanningContext& parent, CollisionWorld& world);

  const Lattice& lattice() const { return lattice_; }
  const PlanningProblem& problem() const { return problem_; }
  const PlannerSettings& settings() const { return settings_; }
  /// The obstacles and the lattice's hulls (queried through CollisionWorld::at).
  CollisionWorld& world() { return world_; }
  /// Largest allowed mass motion between consecutive states [m].
  double stepBound() const { return step_bound_; }
  /// The planner's stop condition (its PhaseDeadline, set once by plan(); a worker's also stops
  /// on its cancelled check), asked between local-planner steps so that a long motion does not
  /// run past the limit; none by default.
  void setStop(std::function<bool()> stop) { stop_ = std::move(stop); }
  bool stopRequested() const { return stop_ && stop_(); }

  /// The node shape for a constraint: one a continuation reached (remember()), else the cached
  /// minimum from the Hermite guess, minimized now when not cached (or the cache is off).
  const Deformation& deformation(const PipeConstraint& c);
  /// A continuation's shape for a node it created (kept even with the cache off: it cannot be
  /// recomputed from the guess). Only while no sibling is checking: it may replace a shape.
  void remember(const PipeConstraint& c, Deformation d);
  /// Marks a constraint as a roadmap node's (its shape is deformation(c)).
  void markNode(const PipeConstraint& c);
  /// Is c a node's constraint (marked, or reached by a continuation)? Independent of the cache.
  bool known(const PipeConstraint& c) const;

  /// One minimization from `start` (continuation), judged.
  Deformation solve(const PipeConstraint& c, const Positions& start);
  /// Is the shape X at pose clear of the obstacles by the margin (by default the problem's)?
  bool collisionFree(const Positions& X, const Eigen::Isometry3d& pose);
  bool collisionFree(const Positions& X, const Eigen::Isometry3d& pose, double margin);
  /// Smallest distance to an obstacle, at most cap [m].
  double clearance(const Positions& X, const Eigen::Isometry3d& pose, double cap);
  /// The same per obstacle (#obstacles).
  std::vector<double> clearances(const Positions& X, const Eigen::Isometry3d& pose, double cap);

  /// The minimizations and collision checks this context ran, and their time.
  const WorkCounts& work() const { return work_; }

 private:
  using Key = std::array<double, 5>;
  static Key keyOf(const PipeConstraint& c) { return {c.x, c.y, c.z, c.theta, c.phi}; }
  Fault judge(const SolveResult& r) const;

  /// Shared by siblings. Entries are never erased, so references to them stay valid.
  struct Shapes {
    std::mutex mutex;
    std::map<Key, Deformation> cache;      ///< minimized from the guess
    std::map<Key, Deformation> continued;  ///< reached by continuation
    std::set<Key> nodes;
  };

  const Lattice& lattice_;
  PlanningProblem problem_;
  CollisionWorld& world_;
  PlannerSettings settings_;
  ShapeSolver solver_;
  double step_bound_;
  std::shared_ptr<Shapes> shapes_;
  Deformation scratch_;  ///< the last uncached lookup (cache off)
  std::function<bool()> stop_;
  WorkCounts work_;
};

}  // namespace defvol
