#pragma once
// One-dimensional searches along a descent direction, for φ(α) = E(x + α d). Both treat a
// non-finite φ (a step that leaves the energy's domain) as "too far" and shorten the step.

#include <functional>

namespace defvol {

/// φ(α), and φ'(α) into *slope when slope is not null and φ(α) is finite.
using LineFunction = std::function<double(double alpha, double* slope)>;

struct LineSearchResult {
  bool ok = false;      ///< conditions met
  double alpha = 0.0;   ///< accepted step (0 when !ok)
  double value = 0.0;   ///< φ(alpha)
  double slope = 0.0;   ///< φ'(alpha), when the search evaluated it
  int evaluations = 0;  ///< calls of φ
};

/// Backtracking to the Armijo condition φ(α) ≤ φ(0) + c1 α φ'(0), halving from alpha0 (with a
/// quadratic-interpolation step when it shortens more). φ' is not needed.
LineSearchResult backtrackingArmijo(const LineFunction& phi, double phi0, double slope0,
                                    double alpha0, double c1 = 1e-4, int max_evaluations = 60);

/// Nocedal & Wright, Algorithms 3.5 and 3.6: a step meeting the strong Wolfe conditions
/// φ(α) ≤ φ(0) + c1 α φ'(0) and |φ'(α)| ≤ c2 |φ'(0)|, by bracketing then cubic-interpolation zoom.
/// The returned alpha is always the last one φ was evaluated at.
LineSearchResult strongWolfe(const LineFunction& phi, double phi0, double slope0, double alpha0,
                             double c1 = 1e-4, double c2 = 0.1, int max_evaluations = 40);

}  // namespace defvol
