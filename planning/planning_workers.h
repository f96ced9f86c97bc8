#pragma once
// Planning work on several threads, each worker with its own collision world (a clone),
// planning context (sharing the node shapes) and continuation motion validator:
// - the roadmap's edge checks (ordered_speculation.h). Which edges are accepted does not depend
//   on the number of threads: a check's result depends on its two states alone, and results
//   are committed in the order the sequential loop would have found them. Accepted motions'
//   records end up in the planner's validator, so the path is recomputed from it as if one
//   thread had checked everything;
// - independent items (forEach): the dense path's segments, its states' clearances and checks.
#include <ompl/base/SpaceInformation.h>

#include <atomic>
#include <functional>
#include <memory>
#include <optional>
#include <vector>

#include "planning/continuation_motion_validator.h"
#include "planning/ordered_speculation.h"

namespace defvol {

class PlanningWorkers {
 public:
  struct Edge {
    const ompl::base::State* from;
    const ompl::base::State* to;
  };

  /// threads ≥ 2 worker threads. ctx and validator are the planner's (the validator checks
  /// motions through ctx); they must outlive the workers.
  PlanningWorkers(int threads, const ompl::base::SpaceInformationPtr& si,
                  const ConfigurationSpace& space, PlanningContext& ctx,
                  ContinuationMotionValidator& validator, MotionRecords& records);
  ~PlanningWorkers();

  int threads() const { return runner_.workers(); }
  /// Keeps a motion's record (taken from a worker's) in the planner's records, which the path is
  /// recomputed from.
  void keep(const ompl::base::State* s1, const ompl::base::State* s2, MotionRecord r);
  /// The key of the motion from s1 to s2 in a MotionRecords.
  MotionKey key(const ompl::base::State* s1, const ompl::base::State* s2) const;

  /// The outcome of
  ///     for i in order: if needed(i): commit(i, validator.checkMotion(edges[i].from, .to))
  /// needed(i) may only turn false as commits happen; group(i) as in OrderedSpeculation.
  /// Every edge's `to` should be a node (PlanningContext::known): a motion to any other state
  /// registers the shape it arrives with, which would make the outcome depend on the order, so
  /// such a loop runs on the calling thread.
  void checkInOrder(const std::vector<Edge>& edges, const std::function<bool(std::size_t)>& needed,
                    const std::function<std::size_t(std::size_t)>& group,
                    const std::function<void(std::size_t, bool)>& commit);

  /// fn(ctx, i) for i in [0, n), on the workers' contexts; fn must write only to item i's own
  /// output.
  void forEach(std::size_t n, const std::function<void(PlanningContext&, std::size_t)>& fn);

  /// fn(validator, kept, i) for i in [0, n), with the workers' motion validators (each checks
  /// through its worker's context, keeping its records in `kept`); fn must write only to item
  /// i's own output.
  void forEachMotion(
      std::size_t n,
      const std::function<void(ContinuationMotionValidator&, MotionRecords&, std::size_t)>& fn);

  /// The minimizations and collision checks of the workers' contexts, summed.
  WorkCounts work() const;
  /// The edges the workers' own validators kept (forEachMotion; checkInOrder's checks are kept
  /// by the planner's validator).
  EdgeCounts edges() const;
  /// The threads, their loops' time and the checks run ahead and dropped.
  ParallelCounts parallel() const;

 private:
  struct Worker {
    std::unique_ptr<CollisionWorld> world;
    std::unique_ptr<PlanningContext> ctx;
    MotionRecords records;  ///< what its validator's checkMotion kept
    std::shared_ptr<ContinuationMotionValidator> validator;
    const std::atomic<bool>* cancel = nullptr;  ///< the running check's, on this worker's thread
  };
  /// fn(worker, i) for i in [0, n), independent items on the workers.
  void forEachWorker(std::size_t n, const std::function<void(Worker&, std::size_t)>& fn);
  const ConfigurationSpace& space_;
  PlanningContext& ctx_;
  ContinuationMotionValidator& validator_;
  MotionRecords& records_;
  std::vector<std::unique_ptr<Worker>> workers_;
  OrderedSpeculation runner_;
};

/// workers->forEach(n, fn), or fn(ctx, i) in order on this thread when workers is nullptr.
void forEach(PlanningWorkers* workers, PlanningContext& ctx, std::size_t n,
             const std::function<void(PlanningContext&, std::size_t)>& fn);

}  // namespace defvol
