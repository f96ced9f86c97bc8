#include "planning/motion_records.h"

#include <cassert>

namespace defvol {

MotionRecord MotionRecords::take(const MotionKey& key) {
  const auto it = records_.find(key);
  assert(it != records_.end() && "only accepted motions have records");
  MotionRecord r = std::move(it->second);
  records_.erase(it);
  return r;
}

}  // namespace defvol
