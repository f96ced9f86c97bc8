#pragma once
// The Wilson score interval for a success rate (Wilson 1927; Newcombe 1998, method 3): unlike
// p ± z·sqrt(p(1-p)/n) it stays inside [0, 1] and does not collapse to a point at 0/n or n/n,
// which is where planner success rates live.
#include <cassert>
#include <cmath>

namespace defvol {

struct RateInterval {
  double lo = 0.0;
  double hi = 1.0;
};

/// z of a two-sided 95 % interval.
constexpr double kZ95 = 1.959963984540054;

/// The interval for `successes` of `n` trials (n ≥ 1).
inline RateInterval wilsonInterval(long long successes, long long n, double z = kZ95) {
  assert(n >= 1 && successes >= 0 && successes <= n);
  const double nn = static_cast<double>(n);
  const double p = static_cast<double>(successes) / nn;
  const double z2 = z * z;
  const double centre = (p + z2 / (2.0 * nn)) / (1.0 + z2 / nn);
  const double half = z / (1.0 + z2 / nn) * std::sqrt(p * (1.0 - p) / nn + z2 / (4.0 * nn * nn));
  // Exact ends: at 0/n the lower bound is 0, at n/n the upper is 1 (rounding would leave 1e-17).
  return {successes == 0 ? 0.0 : centre - half, successes == n ? 1.0 : centre + half};
}

}  // namespace defvol
