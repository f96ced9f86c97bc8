#include "body/initial_guess.h"

#include <Eigen/Geometry>
#include <Eigen/SparseCholesky>
#include <algorithm>
#include <cassert>
#include <cmath>
#include <utility>
#include <vector>

#include "body/energy.h"
#include "core/units.h"

namespace defvol {

using Eigen::Vector3d;

namespace {

// The rotation of smallest angle taking unit vector a onto unit vector b.
Eigen::Matrix3d minimalRotation(const Vector3d& a, const Vector3d& b) {
  const double c = a.dot(b);
  if (c < -1.0 + 1e-12)
    return Eigen::AngleAxisd(kPi, Vector3d::UnitZ()).toRotationMatrix();
  return Eigen::Quaterniond::FromTwoVectors(a, b).toRotationMatrix();
}

struct Hermite {
  Vector3d p0, m0, p1, m1;
  Vector3d point(double t) const {
    const double t2 = t * t, t3 = t2 * t;
    return (2 * t3 - 3 * t2 + 1) * p0 + (t3 - 2 * t2 + t) * m0 + (-2 * t3 + 3 * t2) * p1 +
           (t3 - t2) * m1;
  }
  Vector3d velocity(double t) const {
    const double t2 = t * t;
    return (6 * t2 - 6 * t) * p0 + (3 * t2 - 4 * t + 1) * m0 + (-6 * t2 + 6 * t) * p1 +
           (3 * t2 - 2 * t) * m1;
  }
};

Hermite curveWithScale(const Vector3d& b, const Vector3d& b_axis, double scale) {
  return {Vector3d::Zero(), scale * Vector3d::UnitX(), b, scale * b_axis};
}

constexpr int kSamples = 128;

double arcLength(const Hermite& h) {
  double len = 0.0;
  Vector3d prev = h.point(0.0);
  for (int i = 1; i <= kSamples; ++i) {
    const Vector3d p = h.point(static_cast<double>(i) / kSamples);
    len += (p - prev).norm();
    prev = p;
  }
  return len;
}

// Does the curve keep moving towards B, at no less than a quarter of its mean speed along the
// chord? Longer tangents than this make it loop back, and cross-sections pile up or overlap.
bool progresses(const Hermite& h) {
  const Vector3d chord = h.p1 - h.p0;
  const double d = chord.norm();
  for (int i = 0; i <= kSamples; ++i) {
    if (h.velocity(static_cast<double>(i) / kSamples).dot(chord) / d < 0.25 * d)
      return false;
  }
  return true;
}

// The tangent scale: the smallest s ≥ |chord| whose curve is as long as the pipe at rest, so the
// guess starts near its rest length instead of compressed along the chord; among curves that
// still progress (see above). When no such curve reaches the rest length (a straight, compressed
// constraint), the scale whose curve is longest, and the smallest such (|chord| when all are
// equal, which gives evenly spaced cross-sections).
double tangentScale(const Vector3d& b, const Vector3d& b_axis, double rest_length) {
  const double d = b.norm();
  double best_s = d, best_len = arcLength(curveWithScale(b, b_axis, d));
  if (best_len >= rest_length)
    return d;
  constexpr int kSteps = 48;
  const double s_max = std::max(4.0 * rest_length, 2.0 * d);
  double prev_s = d;
  for (int i = 1; i <= kSteps; ++i) {
    const double s = d + (s_max - d) * i / kSteps;
    const Hermite h = curveWithScale(b, b_axis, s);
    if (!progresses(h))
      break;
    const double len = arcLength(h);
    if (len >= rest_length) {
      double lo = prev_s, hi = s;  // bisect to the rest length
      for (int k = 0; k < 40; ++k) {
        const double mid = 0.5 * (lo + hi);
        (arcLength(curveWithScale(b, b_axis, mid)) >= rest_length ? hi : lo) = mid;
      }
      return hi;
    }
    if (len > best_len * (1.0 + 1e-9))
      best_s = s, best_len = len;
    prev_s = s;
  }
  return best_s;
}

Positions guessWithScale(const Lattice& lattice, const PipeConstraint& constraint, double scale) {
  const Hermite curve = curveWithScale(constraint.centre(), constraint.axis(), scale);

  // The minimal rotation onto B's axis and B's own orientation R_B differ by a roll about that
  // axis (R_B has no roll in yaw–pitch terms, which is not the same as "no rotation about the
  // axis"). Left alone, that roll lands as a twist of the last cell; spread evenly along the pipe,
  // it is the least-twisted shape that meets face B.
  const Eigen::Matrix3d roll_at_b =
      minimalRotation(Vector3d::UnitX(), constraint.axis()).transpose() * constraint.rotation();
  const double roll = std::atan2(roll_at_b(2, 1), roll_at_b(1, 1));

  const int nx = lattice.nx();
  const Positions& rest = lattice.rest();
  Positions X(lattice.massCount(), 3);
  // Stations at equal arc length, not equal parameter: with long tangents the curve's speed
  // varies several-fold, and equal parameter steps would compress the middle of the pipe.
  constexpr int kTable = 1024;
  std::vector<double> cumulative(kTable + 1, 0.0);
  for (int k = 1; k <= kTable; ++k) {
    cumulative[k] = cumulative[k - 1] + (curve.point(static_cast<double>(k) / kTable) -
                                         curve.point(static_cast<double>(k - 1) / kTable))
                                            .norm();
  }
  for (int i = 0; i < nx; ++i) {
    const double target = cumulative.back() * i / (nx - 1);
    const int seg = std::clamp<int>(
        static_cast<int>(std::lower_bound(cumulative.begin(), cumulative.end(), target) -
                         cumulative.begin()),
        1, kTable);
    const double span = cumulative[seg] - cumulative[seg - 1];
    const double frac = span > 0.0 ? (target - cumulative[seg - 1]) / span : 0.0;
    const double t = i == nx - 1 ? 1.0 : (seg - 1 + std::clamp(frac, 0.0, 1.0)) / kTable;
    const Vector3d point = curve.point(t);
    Vector3d tangent = curve.velocity(t);
    // A cusp (zero velocity) can only come from a degenerate constraint; keep A's direction.
    tangent = tangent.norm() > 1e-12 * scale ? tangent.normalized() : Vector3d::UnitX();
    const Eigen::Matrix3d R = minimalRotation(Vector3d::UnitX(), tangent) *
                              Eigen::AngleAxisd(t * roll, Vector3d::UnitX()).toRotationMatrix();
    for (int j = 0; j < lattice.ny(); ++j)
      for (int k = 0; k < lattice.nz(); ++k) {
        const int m = lattice.index(i, j, k);
        Vector3d offset = rest.row(m).transpose();
        offset.x() = 0.0;
        X.row(m) = (point + R * offset).transpose();
      }
  }
  constraint.fixedMasses(lattice).apply(X);
  return X;
}

}  // namespace

Positions hermiteGuess(const Lattice& lattice, const PipeConstraint& constraint) {
  const double d = constraint.centre().norm();
  const double scale = tangentScale(constraint.centre(), constraint.axis(), lattice.length());
  Positions X = guessWithScale(lattice, constraint, scale);
  // A curve as long as the pipe between faces pushed together curls: where its radius is below
  // half the section, cells turn inside out, outside the finite elements' domain (neo-Hookean:
  // J ≤ 0; measured on the default pipe at 0.7,0.2,0.05,40,10: two cells). Shorter tangents
  // trade the curl for compression along the curve; take the longest whose energy is finite.
  // (The springs' energy is finite on any curl: their guess stays as it was.)
  if (std::isfinite(energy(lattice, X)))
    return X;
  constexpr int kTries = 8;
  for (int k = 1; k <= kTries; ++k) {
    Positions Y = guessWithScale(lattice, constraint, scale + (d - scale) * k / kTries);
    if (std::isfinite(energy(lattice, Y)))
      return Y;
  }
  return X;
}

Positions restGuess(const Lattice& lattice, const FixedMasses& fixed) {
  // Moving only the fixed masses would crush the cells next to a poked mass (a poke as deep as
  // the spacing puts two masses on top of each other, outside the energy's domain). Spread the
  // prescribed displacements instead: the free masses' displacement u is harmonic on the spring
  // graph (L_ff u_f = −L_fc u_c, edge weights 1/rest²), which keeps every cell open for moderate
  // pokes and decays with distance from the poke.
  const int n = lattice.massCount();
  const std::vector<bool> is_fixed = fixed.mask(n);
  std::vector<int> slot(n, -1);
  int free_count = 0;
  for (int m = 0; m < n; ++m)
    if (!is_fixed[m])
      slot[m] = free_count++;
  Positions U = Positions::Zero(n, 3);
  for (size_t r = 0; r < fixed.indices.size(); ++r) {
    const int m = fixed.indices[r];
    U.row(m) = fixed.targets.row(static_cast<Eigen::Index>(r)) - lattice.rest().row(m);
  }
  if (free_count > 0) {
    std::vector<Eigen::Triplet<double>> entries;
    Eigen::MatrixXd rhs = Eigen::MatrixXd::Zero(free_count, 3);
    for (const StraightSpring& s : lattice.straightSprings()) {
      const double w = 1.0 / (s.rest * s.rest);
      for (const auto& [a, b] : {std::pair{s.p, s.q}, std::pair{s.q, s.p}}) {
        if (slot[a] < 0)
          continue;
        entries.emplace_back(slot[a], slot[a], w);
        if (slot[b] >= 0)
          entries.emplace_back(slot[a], slot[b], -w);
        else
          rhs.row(slot[a]) += w * U.row(b);
      }
    }
    Eigen::SparseMatrix<double> L(free_count, free_count);
    L.setFromTriplets(entries.begin(), entries.end());
    // Every free mass is connected to a fixed one through the lattice, so L_ff is SPD.
    const Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> ldlt(L);
    assert(ldlt.info() == Eigen::Success);
    const Eigen::MatrixXd u = ldlt.solve(rhs);
    for (int m = 0; m < n; ++m)
      if (slot[m] >= 0)
        U.row(m) = u.row(slot[m]);
  }
  Positions X = lattice.rest() + U;
  fixed.apply(X);
  return X;
}

}  // namespace defvol
