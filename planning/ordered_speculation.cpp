#include "planning/ordered_speculation.h"

#include <algorithm>
#include <set>
#include <utility>

#include "core/stopwatch.h"

namespace defvol {

OrderedSpeculation::OrderedSpeculation(int workers)
    : slots_(static_cast<std::size_t>(std::max(1, workers))) {
  for (int w = 0; w < this->workers(); ++w)
    threads_.emplace_back([this, w] { work(w); });
}

OrderedSpeculation::~OrderedSpeculation() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    quit_ = true;
  }
  work_cv_.notify_all();
  for (std::thread& t : threads_)
    t.join();
}

void OrderedSpeculation::work(int worker) {
  Slot& slot = slots_[static_cast<std::size_t>(worker)];
  std::unique_lock<std::mutex> lock(mutex_);
  for (;;) {
    work_cv_.wait(lock, [&] { return quit_ || (slot.busy && !slot.running && !slot.done); });
    if (quit_)
      return;
    slot.running = true;
    const std::size_t index = slot.index;
    const Check& check = *check_;
    lock.unlock();
    const Stopwatch watch;
    bool result = false;
    std::exception_ptr error;
    try {
      result = check(worker, index, slot.cancel);
    } catch (...) {
      error = std::current_exception();
    }
    const double seconds = watch.seconds();
    lock.lock();
    slot.result = result;
    slot.error = error;
    slot.seconds = seconds;
    slot.running = false;
    slot.done = true;
    done_cv_.notify_one();
  }
}

bool OrderedSpeculation::launch(const Loop& loop, std::size_t next, std::vector<char>& launched) {
  auto idle = std::find_if(slots_.begin(), slots_.end(), [](const Slot& s) { return !s.busy; });
  if (idle == slots_.end())
    return false;
  // The cursor's own check first: nothing commits without it. Then, ahead of it, the first
  // candidate whose group no running check shares (it cannot be made unneeded by them), else
  // simply the first.
  std::size_t pick = loop.n;
  if (!launched[next] && loop.needed(next)) {
    pick = next;
  } else {
    std::set<std::size_t> running;
    if (loop.group)
      for (const Slot& s : slots_)
        if (s.busy && !s.cancel)
          running.insert(loop.group(s.index));
    std::size_t first = loop.n;
    for (std::size_t j = next + 1; j < loop.n && pick == loop.n; ++j) {
      if (launched[j] || !loop.needed(j))
        continue;
      if (first == loop.n)
        first = j;
      if (loop.group && running.count(loop.group(j)) == 0)
        pick = j;
    }
    if (pick == loop.n)
      pick = first;
  }
  if (pick == loop.n)
    return false;
  launched[pick] = 1;
  idle->busy = true;
  idle->done = false;
  idle->index = pick;
  idle->cancel.store(false);
  ++counts_.checks;
  work_cv_.notify_all();
  return true;
}

void OrderedSpeculation::collect(const Loop& loop, std::size_t next,
                                 std::vector<signed char>& results, std::vector<char>& launched) {
  for (Slot& s : slots_) {
    if (!s.busy || !s.done)
      continue;
    // A cancelled check's result is not the check's own (it stopped early): never keep it, and
    // let it run again should the cursor find it needed after all.
    if (s.error && !failure_)
      failure_ = s.error;
    s.error = nullptr;
    if (s.cancel)
      launched[s.index] = 0;
    if (s.index >= next && !s.cancel) {
      results[s.index] = s.result ? 1 : 0;
      // A passed check of a group settles the group's later candidates: if it commits they
      // are made unneeded, and if it turns out unneeded itself, so are they. Stop them now.
      if (s.result && loop.group)
        for (Slot& other : slots_)
          if (other.busy && !other.done && other.index > s.index &&
              loop.group(other.index) == loop.group(s.index))
            other.cancel.store(true);
    }
    counts_.busy_seconds += s.seconds;
    s.busy = false;
    s.done = false;
  }
}

void OrderedSpeculation::run(const Loop& loop) {
  if (loop.n == 0)
    return;
  const Stopwatch watch;
  const long checks_before = counts_.checks;
  std::vector<char> launched(loop.n, 0);
  std::vector<signed char> results(loop.n, -1);
  long commits = 0;
  std::unique_lock<std::mutex> lock(mutex_);
  check_ = &loop.check;
  std::size_t next = 0;
  failure_ = nullptr;
  while (next < loop.n) {
    collect(loop, next, results, launched);
    if (failure_)
      break;
    if (!loop.needed(next)) {
      for (Slot& s : slots_)
        if (s.busy && s.index == next)
          s.cancel.store(true);
      ++next;
      continue;
    }
    if (results[next] >= 0) {
      const bool ok = results[next] == 1;
      lock.unlock();
      loop.commit(next, ok);
      lock.lock();
      ++commits;
      ++next;
      // The commit may have made checks ahead unneeded: stop them.
      for (Slot& s : slots_)
        if (s.busy && s.index >= next && !s.cancel && !loop.needed(s.index))
          s.cancel.store(true);
      continue;
    }
    while (launch(loop, next, launched)) {
    }
    done_cv_.wait(lock, [&] {
      return std::any_of(slots_.begin(), slots_.end(),
                         [](const Slot& s) { return s.busy && s.done; });
    });
  }
  // Checks still running ahead are all unneeded now: stop them and wait.
  for (Slot& s : slots_)
    if (s.busy)
      s.cancel.store(true);
  done_cv_.wait(lock, [&] {
    return std::none_of(slots_.begin(), slots_.end(),
                        [](const Slot& s) { return s.busy && !s.done; });
  });
  collect(loop, loop.n, results, launched);
  check_ = nullptr;
  counts_.discarded += counts_.checks - checks_before - commits;
  counts_.run_seconds += watch.seconds();
  if (failure_)
    std::rethrow_exception(std::exchange(failure_, nullptr));
}

}  // namespace defvol
