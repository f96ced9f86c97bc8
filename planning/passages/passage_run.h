#pragma once
// What a passage gives the roadmap: a run of free configurations in order (passage_sampler.h).
#include <cstddef>
#include <vector>

#include "planning/configuration.h"

namespace defvol {

/// A run of free states a small motion apart, and where along its row each lies.
struct PassageRun {
  std::vector<Configuration> states;
  /// Per state: face A's arc length on the row's track, or the rigid pass's parameter.
  std::vector<double> params;
  std::size_t row = 0;  ///< the row it came from (PassageSampler::between), or kNoRow
  /// Each state's motion from the one before was checked and kept in the plan's records when
  /// the run was made (threading_sampler.h), so the roadmap joins them as they are.
  bool edges_checked = false;
  /// Not on a row: a run of two (a run's end and an end shape relaxed at one of its faces), or a
  /// run's end gone on with a face held (PassageSampler::heldEnds).
  static constexpr std::size_t kNoRow = static_cast<std::size_t>(-1);
};

}  // namespace defvol
