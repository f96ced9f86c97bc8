#pragma once
// The one quantile every statistic of the project uses (bench tables, sweeps, OMPL logs): linear
// interpolation between order statistics, R's type 7 and numpy's default, so a median and a 95th
// percentile read the same in every table.
#include <algorithm>
#include <cmath>
#include <vector>

namespace defvol {

/// The q-quantile of v, q in [0, 1], by linear interpolation between order statistics (0 for an
/// empty v).
inline double quantile(std::vector<double> v, double q) {
  if (v.empty())
    return 0.0;
  std::sort(v.begin(), v.end());
  const double at = q * static_cast<double>(v.size() - 1);
  const size_t below = static_cast<size_t>(std::floor(at));
  const size_t above = std::min(below + 1, v.size() - 1);
  return v[below] + (at - static_cast<double>(below)) * (v[above] - v[below]);
}

/// The median of v (0 for an empty v).
inline double median(std::vector<double> v) {
  return quantile(std::move(v), 0.5);
}

}  // namespace defvol
