#include "planning/planning_stats.h"

namespace defvol {

WorkCounts& WorkCounts::operator+=(const WorkCounts& o) {
  minimization_seconds += o.minimization_seconds;
  collision_seconds += o.collision_seconds;
  minimizations += o.minimizations;
  collision_checks += o.collision_checks;
  return *this;
}

double WorkCounts::secondsPerMinimization() const {
  return minimizations > 0 ? minimization_seconds / static_cast<double>(minimizations) : 0.0;
}

double WorkCounts::secondsPerCollisionCheck() const {
  return collision_checks > 0 ? collision_seconds / static_cast<double>(collision_checks) : 0.0;
}

EdgeCounts& EdgeCounts::operator+=(const EdgeCounts& o) {
  tried += o.tried;
  valid += o.valid;
  for (int r = 0; r < kFaultCount; ++r)
    rejected[r] += o.rejected[r];
  local_steps += o.local_steps;
  cached += o.cached;
  retried += o.retried;
  return *this;
}

}  // namespace defvol
