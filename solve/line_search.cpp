#include "solve/line_search.h"

#include <algorithm>
#include <cmath>

namespace defvol {

LineSearchResult backtrackingArmijo(const LineFunction& phi, double phi0, double slope0,
                                    double alpha0, double c1, int max_evaluations) {
  LineSearchResult r;
  double alpha = alpha0;
  for (r.evaluations = 1; r.evaluations <= max_evaluations; ++r.evaluations) {
    const double v = phi(alpha, nullptr);
    if (std::isfinite(v) && v <= phi0 + c1 * alpha * slope0) {
      r.ok = true;
      r.alpha = alpha;
      r.value = v;
      return r;
    }
    double next = 0.5 * alpha;
    if (std::isfinite(v)) {
      // Minimizer of the quadratic through φ(0), φ'(0), φ(α), kept within [α/10, α/2].
      const double denom = 2.0 * (v - phi0 - slope0 * alpha);
      if (denom > 0.0)
        next = std::clamp(-slope0 * alpha * alpha / denom, 0.1 * alpha, 0.5 * alpha);
    }
    alpha = next;
  }
  r.evaluations = max_evaluations;
  return r;
}

namespace {

// Minimizer of the cubic through (a, fa, da) and (b, fb, db), safeguarded into the interval.
double cubicStep(double a, double fa, double da, double b, double fb, double db) {
  const double lo = std::min(a, b), hi = std::max(a, b);
  const double d1 = da + db - 3.0 * (fa - fb) / (a - b);
  const double disc = d1 * d1 - da * db;
  double x = 0.5 * (a + b);
  if (disc >= 0.0) {
    const double d2 = std::copysign(std::sqrt(disc), b - a);
    const double den = db - da + 2.0 * d2;
    if (den != 0.0)
      x = b - (b - a) * (db + d2 - d1) / den;
  }
  const double margin = 0.1 * (hi - lo);
  if (!std::isfinite(x) || x < lo + margin || x > hi - margin)
    x = 0.5 * (a + b);
  return x;
}

}  // namespace

LineSearchResult strongWolfe(const LineFunction& phi, double phi0, double slope0, double alpha0,
                             double c1, double c2, int max_evaluations) {
  LineSearchResult r;
  auto eval = [&](double alpha, double* slope) {
    ++r.evaluations;
    return phi(alpha, slope);
  };
  auto accept = [&](double alpha, double v, double s) {
    r.ok = true;
    r.alpha = alpha;
    r.value = v;
    r.slope = s;
    return r;
  };

  // Zoom inside [lo, hi], lo being the best point meeting sufficient decrease. When hi is outside
  // the domain, its value is +∞ and bisection stands in for interpolation.
  auto zoom = [&](double lo, double flo, double dlo, double hi, double fhi, double dhi) {
    while (r.evaluations < max_evaluations) {
      double alpha = std::isfinite(fhi) ? cubicStep(lo, flo, dlo, hi, fhi, dhi) : 0.5 * (lo + hi);
      double s = 0.0;
      const double v = eval(alpha, &s);
      if (!std::isfinite(v) || v > phi0 + c1 * alpha * slope0 || v >= flo) {
        hi = alpha, fhi = v, dhi = s;
      } else {
        if (std::abs(s) <= -c2 * slope0)
          return accept(alpha, v, s);
        if (s * (hi - lo) >= 0.0)
          hi = lo, fhi = flo, dhi = dlo;
        lo = alpha, flo = v, dlo = s;
      }
      if (std::abs(hi - lo) <= 1e-14 * std::max(1.0, std::abs(lo)))
        break;
    }
    // Out of evaluations: the best sufficient-decrease point still makes progress, but it may
    // not be the last evaluated, so say so by re-evaluating it.
    if (lo > 0.0) {
      double s = 0.0;
      const double v = eval(lo, &s);
      LineSearchResult out = accept(lo, v, s);
      out.ok = std::isfinite(v) && v < phi0;
      return out;
    }
    r.ok = false;
    return r;
  };

  double prev = 0.0, fprev = phi0, dprev = slope0;
  double alpha = alpha0;
  while (r.evaluations < max_evaluations) {
    double s = 0.0;
    const double v = eval(alpha, &s);
    if (!std::isfinite(v) || v > phi0 + c1 * alpha * slope0 || (prev > 0.0 && v >= fprev)) {
      return zoom(prev, fprev, dprev, alpha, v, s);
    }
    if (std::abs(s) <= -c2 * slope0)
      return accept(alpha, v, s);
    if (s >= 0.0)
      return zoom(alpha, v, s, prev, fprev, dprev);
    prev = alpha, fprev = v, dprev = s;
    alpha *= 2.0;
  }
  r.ok = false;
  return r;
}

}  // namespace defvol
