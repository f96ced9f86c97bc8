#pragma once
// How many threads a "0: every core" request means, for the planning commands and the Python
// module alike.
#include <algorithm>
#include <thread>

namespace defvol {

/// threads when > 0, else every core the machine reports (at least 1).
inline int threadCount(int threads) {
  return threads > 0 ? threads : std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
}

}  // namespace defvol
