#pragma once
// A planned path as the renderer needs it: every dense state's configuration and its masses in
// the world, read from path.json (path_file.h) or taken from a PlanResult; and its resampling
// at even spacing for animation frames and snapshots.
#include <string>
#include <vector>

#include "body/lattice.h"
#include "core/result.h"
#include "planning/local_planner.h"

namespace defvol {

struct DensePath {
  std::string scenario_file;  ///< from path.json (empty when it does not say)
  std::string scenario_name;
  std::array<int, 3> dims{};
  std::array<double, 3> spacing{};
  std::vector<Configuration> configurations;
  std::vector<Positions> world;  ///< #N by 3 mass positions per state
};

/// From the planner's own result.
DensePath densePath(const std::vector<PathState>& states, const LatticeSettings& object);

/// Arc length along the path: the largest mass motion between consecutive states, summed [m].
std::vector<double> arcLength(const DensePath& path);

struct ResampleStats {
  int exact = 0;        ///< samples that fell on a state
  int reminimized = 0;  ///< between two states: re-minimized, warm-started from the nearer
  int blended = 0;      ///< re-minimization failed or jumped away: positions interpolated
};

/// count ≥ 1 states at even arc-length spacing from the first state to the last. A sample between
/// two states takes the interpolated configuration (planning/configuration.h) and minimizes its
/// shape from the nearer state's (a warm start: quasi-static, so it lands on the same branch);
/// if that fails or moves a mass further than the two states are apart, it takes the linear
/// blend of their positions instead, and says so in the stats.
///   returns count #N by 3 world positions
std::vector<Positions> resamplePath(const Lattice& lattice, const DensePath& path, int count,
                                    ResampleStats* stats = nullptr);

}  // namespace defvol
