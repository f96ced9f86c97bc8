#include "planning/planning_workers.h"

#include <algorithm>
#include <array>

namespace defvol {

PlanningWorkers::PlanningWorkers(int threads, const ompl::base::SpaceInformationPtr& si,
                                 const ConfigurationSpace& space, PlanningContext& ctx,
                                 ContinuationMotionValidator& validator, MotionRecords& records)
    : space_(space), ctx_(ctx), validator_(validator), records_(records), runner_(threads) {
  for (int w = 0; w < runner_.workers(); ++w) {
    auto worker = std::make_unique<Worker>();
    worker->world = ctx.world().clone();
    worker->ctx = std::make_unique<PlanningContext>(ctx, *worker->world);
    // A cancelled check stops like one at the time limit; its result is dropped.
    worker->ctx->setStop([w = worker.get(), &ctx] {
      return (w->cancel && w->cancel->load(std::memory_order_relaxed)) || ctx.stopRequested();
    });
    worker->validator =
        std::make_shared<ContinuationMotionValidator>(si, space, *worker->ctx, worker->records);
    workers_.push_back(std::move(worker));
  }
}

PlanningWorkers::~PlanningWorkers() = default;

void PlanningWorkers::checkInOrder(const std::vector<Edge>& edges,
                                   const std::function<bool(std::size_t)>& needed,
                                   const std::function<std::size_t(std::size_t)>& group,
                                   const std::function<void(std::size_t, bool)>& commit) {
  const bool to_nodes = std::all_of(edges.begin(), edges.end(), [&](const Edge& e) {
    return ctx_.known(space_.configuration(e.to).constraint);
  });
  if (!to_nodes) {
    for (std::size_t i = 0; i < edges.size(); ++i)
      if (needed(i))
        commit(i, validator_.checkMotion(edges[i].from, edges[i].to));
    return;
  }
  // Each check's records are the worker's answer, kept by the planner when the result commits.
  // A motion rejected for good before the loop is not checked; one rejected earlier in the loop
  // is answered from that rejection when it commits, as checkMotion would have answered it.
  std::vector<MotionCheck> checks(edges.size());
  std::vector<MotionKey> keys;
  std::vector<char> rejected_before;
  for (const Edge& e : edges) {
    keys.push_back(key(e.from, e.to));
    rejected_before.push_back(records_.rejection(keys.back()) != nullptr);
  }
  OrderedSpeculation::Loop loop;
  loop.n = edges.size();
  loop.needed = needed;
  loop.group = group;
  loop.check = [&](int w, std::size_t i, const std::atomic<bool>& cancel) {
    if (rejected_before[i])
      return false;
    Worker& worker = *workers_[static_cast<std::size_t>(w)];
    worker.cancel = &cancel;
    checks[i] = worker.validator->check(edges[i].from, edges[i].to, nullptr);
    worker.cancel = nullptr;
    return checks[i].valid;
  };
  loop.commit = [&](std::size_t i, bool ok) {
    // Counted and kept by the planner's validator, as if it had checked the edge itself (a
    // dropped check's work still counts in its worker's minimizations and collision checks).
    if (rejected_before[i] || records_.rejection(keys[i])) {
      records_.keepCached();
      commit(i, false);
      return;
    }
    validator_.keep(std::move(checks[i]));
    commit(i, ok);
  };
  runner_.run(loop);
}

void PlanningWorkers::forEachWorker(std::size_t n,
                                    const std::function<void(Worker&, std::size_t)>& fn) {
  OrderedSpeculation::Loop loop;
  loop.n = n;
  loop.needed = [](std::size_t) { return true; };
  loop.check = [&](int w, std::size_t i, const std::atomic<bool>&) {
    fn(*workers_[static_cast<std::size_t>(w)], i);
    return true;
  };
  loop.commit = [](std::size_t, bool) {};
  runner_.run(loop);
}

void PlanningWorkers::forEach(std::size_t n,
                              const std::function<void(PlanningContext&, std::size_t)>& fn) {
  forEachWorker(n, [&](Worker& w, std::size_t i) { fn(*w.ctx, i); });
}

void PlanningWorkers::forEachMotion(
    std::size_t n,
    const std::function<void(ContinuationMotionValidator&, MotionRecords&, std::size_t)>& fn) {
  forEachWorker(n, [&](Worker& w, std::size_t i) { fn(*w.validator, w.records, i); });
}

void PlanningWorkers::keep(const ompl::base::State* s1, const ompl::base::State* s2,
                           MotionRecord r) {
  records_.add(key(s1, s2), std::move(r));
}

MotionKey PlanningWorkers::key(const ompl::base::State* s1, const ompl::base::State* s2) const {
  return validator_.key(s1, s2);
}

void forEach(PlanningWorkers* workers, PlanningContext& ctx, std::size_t n,
             const std::function<void(PlanningContext&, std::size_t)>& fn) {
  if (workers) {
    workers->forEach(n, fn);
    return;
  }
  for (std::size_t i = 0; i < n; ++i)
    fn(ctx, i);
}

WorkCounts PlanningWorkers::work() const {
  WorkCounts sum;
  for (const auto& worker : workers_)
    sum += worker->ctx->work();
  return sum;
}

EdgeCounts PlanningWorkers::edges() const {
  EdgeCounts sum;
  for (const auto& worker : workers_)
    sum += worker->records.edges();
  return sum;
}

ParallelCounts PlanningWorkers::parallel() const {
  ParallelCounts p;
  p.threads = threads();
  p.edges_discarded = runner_.counts().discarded;
  p.seconds = runner_.counts().run_seconds;
  p.worker_busy_seconds = runner_.counts().busy_seconds;
  return p;
}

}  // namespace defvol
