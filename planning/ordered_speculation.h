#pragma once
// Runs a loop of expensive checks on several threads with the outcome of running it on one:
//
//     for (i = 0; i < n; ++i)
//       if (needed(i)) commit(i, check(i));
//
// This is PRM's edge loop: a new milestone's candidate neighbours in order, each tried only if
// it is not yet in the milestone's component, each accepted edge uniting components. The
// checks ahead of the commit cursor run speculatively on idle workers; commits happen in order
// on the calling thread, and a check that the commits show unneeded is cancelled and its result
// dropped. The outcome (which checks commit, with what result, in what order) is therefore the
// sequential one whatever the number of threads, provided that
//   - check(i) depends on i alone (not on other checks or on which worker runs it), and
//   - needed(i) only ever turns from true to false as commits happen.
#include <atomic>
#include <condition_variable>
#include <cstddef>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace defvol {

class OrderedSpeculation {
 public:
  /// check(worker, i, cancel): runs on worker `worker` (0 … workers−1, one check at a time per
  /// worker); `cancel` turns true when the result is no longer wanted, so a long check may stop
  /// early (its result is then dropped).
  using Check = std::function<bool(int worker, std::size_t i, const std::atomic<bool>& cancel)>;

  struct Loop {
    std::size_t n = 0;
    std::function<bool(std::size_t)> needed;  ///< called on the calling thread only
    /// Checks of one group make each other unneeded once one passes (PRM: candidate edges
    /// between the same two components): idle workers prefer a candidate whose group no running
    /// check shares, and a passed check stops the running later ones of its group. A check's
    /// success must make every later check of its group unneeded. Optional.
    std::function<std::size_t(std::size_t)> group;
    Check check;
    std::function<void(std::size_t, bool)> commit;  ///< in order, on the calling thread
  };

  struct Counts {
    long checks = 0;            ///< checks run (committed or not)
    long discarded = 0;         ///< run ahead and then not needed (cancelled or finished unneeded)
    double run_seconds = 0.0;   ///< wall time inside run()
    double busy_seconds = 0.0;  ///< summed over workers: time spent checking
  };

  /// workers ≥ 1 threads of its own (the calling thread only schedules and commits).
  explicit OrderedSpeculation(int workers);
  ~OrderedSpeculation();
  OrderedSpeculation(const OrderedSpeculation&) = delete;
  OrderedSpeculation& operator=(const OrderedSpeculation&) = delete;

  int workers() const { return static_cast<int>(slots_.size()); }
  /// Runs the loop. A check that throws ends it: the running checks are cancelled and waited
  /// for, and the exception is rethrown here, on the calling thread (a worker's would end the
  /// process).
  void run(const Loop& loop);
  const Counts& counts() const { return counts_; }

 private:
  struct Slot {
    bool busy = false;     ///< assigned a check that has not been collected
    bool running = false;  ///< its worker has taken it
    bool done = false;
    std::size_t index = 0;
    bool result = false;
    double seconds = 0.0;      ///< the check's time, collected under the mutex
    std::exception_ptr error;  ///< what the check threw, if it did
    std::atomic<bool> cancel{false};
  };
  void work(int worker);
  bool launch(const Loop& loop, std::size_t next, std::vector<char>& launched);
  void collect(const Loop& loop, std::size_t next, std::vector<signed char>& results,
               std::vector<char>& launched);

  std::vector<Slot> slots_;
  std::vector<std::thread> threads_;
  std::mutex mutex_;
  std::condition_variable work_cv_, done_cv_;
  const Check* check_ = nullptr;  ///< the running loop's check, under mutex_
  std::exception_ptr failure_;    ///< the first error collected in the running loop
  bool quit_ = false;
  Counts counts_;
};

}  // namespace defvol
