#pragma once
// Ctrl-C (or a scheduler's SIGTERM) during a long verb (planning, writing frames): while an
// InterruptScope lives, SIGINT and SIGTERM only raise its flag, which the work polls to stop
// cleanly — a planner reports "interrupted", a frame writer removes what it wrote — instead of the
// process dying mid-file.
#include <atomic>

namespace defvol::app {

class InterruptScope {
 public:
  InterruptScope();   ///< lowers the flag and installs the handler
  ~InterruptScope();  ///< restores the handler that was there before
  InterruptScope(const InterruptScope&) = delete;
  InterruptScope& operator=(const InterruptScope&) = delete;

  /// Raised by SIGINT or SIGTERM since the scope began.
  static const std::atomic<bool>& flag();
  static bool raised() { return flag().load(); }

 private:
  void (*previous_int_)(int);
  void (*previous_term_)(int);
};

}  // namespace defvol::app
