#include "planning/path_smoothing.h"

#include <algorithm>
#include <cassert>

namespace defvol {

namespace ob = ompl::base;

const MotionRecord* PathSmoother::record(const ob::State* a, const ob::State* b) const {
  const MotionRecord* r = validator_.records().find(space_.key(a), space_.key(b));
  return r ? r : validator_.records().find(space_.key(b), space_.key(a));
}

PathSmoother::Measure PathSmoother::measure(const std::vector<ob::State*>& states, size_t from,
                                            size_t to) const {
  Measure m;
  for (size_t k = from; k < to; ++k) {
    const MotionRecord* r = record(states[k], states[k + 1]);
    assert(r && "every edge of a path was checked by the motion validator");
    m.length += r->length;
    m.max_energy = std::max(m.max_energy, r->max_energy);
  }
  return m;
}

void PathSmoother::shortcut(std::vector<ob::State*>& states,
                            const std::function<bool()>& stop) const {
  constexpr int kTriesPerWaypoint = 3;
  for (size_t i = 0; i + 2 < states.size() && !stop(); ++i) {
    int tries = 0;
    for (size_t j = states.size() - 1; j >= i + 2 && tries < kTriesPerWaypoint && !stop();
         --j, ++tries) {
      const Measure old = measure(states, i, j);
      if (!si_->checkMotion(states[i], states[j]))
        continue;
      const MotionRecord* r =
          validator_.records().find(space_.key(states[i]), space_.key(states[j]));
      if (r->length < old.length && r->max_energy <= old.max_energy * (1.0 + 1e-9)) {
        for (size_t k = i + 1; k < j; ++k)
          si_->freeState(states[k]);
        states.erase(states.begin() + static_cast<long>(i) + 1,
                     states.begin() + static_cast<long>(j));
        break;
      }
    }
  }
}

}  // namespace defvol
