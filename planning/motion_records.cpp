#include "planning/motion_records.h"

#include <cassert>

namespace defvol {

bool MotionRecords::keep(MotionCheck c) {
  ++edges_.tried;
  if (c.valid)
    ++edges_.valid;
  else
    ++edges_.rejected[static_cast<int>(c.fault)];
  if (definite(c) && !rejected_.emplace(c.key, c.fault).second)
    ++edges_.retried;
  edges_.local_steps += c.steps;
  for (auto& [key, record] : c.records)
    add(std::move(key), std::move(record));
  return c.valid;
}

MotionRecord MotionRecords::take(const MotionKey& key) {
  const auto it = records_.find(key);
  assert(it != records_.end() && "only accepted motions have records");
  MotionRecord r = std::move(it->second);
  records_.erase(it);
  return r;
}

}  // namespace defvol
