#pragma once
// When a plan's work must stop, phase by phase: the search until its share of the time limit,
// smoothing until what the dense path needs is left, the replays of accepted motions never. A
// request (Ctrl-C) stops the first two at once. One per plan, given once to its context (the
// local planner asks it between steps) and to the search; plan() moves it from phase to phase.
#include <atomic>
#include <limits>

#include "core/stopwatch.h"

namespace defvol {

class PhaseDeadline {
 public:
  ///   request  set to stop early (may be null); watch  the plan's clock; both outlive this
  PhaseDeadline(const std::atomic<bool>* request, const Stopwatch& watch)
      : request_(request), watch_(watch) {}

  /// The phase: stop on a request or once the plan's clock passes `until` [s].
  void stopAt(double until) {
    until_ = until;
    stoppable_ = true;
  }
  /// The phase: never stop (the replays: their steps were all accepted).
  void never() { stoppable_ = false; }

  /// Has the caller asked to stop?
  bool requested() const { return request_ && request_->load(); }
  /// Must the phase's work stop now?
  bool operator()() const { return stoppable_ && (requested() || watch_.seconds() > until_); }

 private:
  const std::atomic<bool>* request_;
  const Stopwatch& watch_;
  double until_ = std::numeric_limits<double>::infinity();
  bool stoppable_ = true;
};

}  // namespace defvol
