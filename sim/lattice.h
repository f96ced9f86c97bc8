#pragma once
// The spring lattice (paper §2.2, DESIGN.md "The model"): immutable rest geometry, springs and
// their constants, built once from LatticeSettings. A shape is just positions (see Positions).

#include <Eigen/Core>
#include <array>
#include <vector>

#include "sim/material.h"
#include "sim/result.h"

namespace defvol {

/// #N by 3 point-mass positions, one row per mass in index order. Row-major so that the flat
/// 3N vector (x0 y0 z0 x1 ...) used by the solvers is a view of the same memory.
using Positions = Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor>;

inline Eigen::Map<Eigen::VectorXd> flat(Positions& x) {
  return Eigen::Map<Eigen::VectorXd>(x.data(), x.size());
}
inline Eigen::Map<const Eigen::VectorXd> flat(const Positions& x) {
  return Eigen::Map<const Eigen::VectorXd>(x.data(), x.size());
}

struct LatticeSettings {
  std::array<int, 3> dims{21, 3, 3};                ///< masses along x (the pipe), y, z; each ≥ 2
  std::array<double, 3> spacing{0.05, 0.05, 0.05};  ///< rest spring lengths lx, ly, lz [m]
  Material material{};                              ///< Lamé constants
  double zeta = 0.5;  ///< ζ in Eq. 11: c² above it adds the extra bending energy; 0 ≤ ζ < 1

  /// Spacing from the overall rest size (length, width, height) of the volume: size/(dims−1).
  static std::array<double, 3> spacingForSize(const std::array<int, 3>& dims,
                                              const std::array<double, 3>& size);
};

/// Eq. 7: E = k (|x_q − x_p| − rest)², k = (l_b l_c / l_a)(μ + λ/2).
struct StraightSpring {
  int p, q;     ///< masses, q = p + e_axis
  int axis;     ///< 0, 1, 2
  double rest;  ///< l_axis
  double k;
};

/// Eq. 10 + 11 at mass p between the springs to a = p + e_α and b = p + e_β (α < β):
/// E = k c² + [c² > ζ] (c² − ζ)/(1 − c²), c = cos of the angle, k = ½ lx ly lz μ.
struct AngularSpring {
  int p, a, b;
  int axis_a, axis_b;
  double k;
};

class Lattice {
 public:
  /// Validates the settings: every dimension ≥ 2, finite positive spacing, a valid material
  /// (see materialFromLame), 0 ≤ ζ < 1.
  static Result<Lattice> create(const LatticeSettings& settings);

  const LatticeSettings& settings() const { return settings_; }
  int nx() const { return settings_.dims[0]; }
  int ny() const { return settings_.dims[1]; }
  int nz() const { return settings_.dims[2]; }
  int massCount() const { return nx() * ny() * nz(); }
  double zeta() const { return settings_.zeta; }
  const std::array<double, 3>& spacing() const { return settings_.spacing; }

  /// DESIGN.md's index: idx(i,j,k) = (i*ny + j)*nz + k.
  int index(int i, int j, int k) const { return (i * ny() + j) * nz() + k; }
  std::array<int, 3> coords(int idx) const {
    return {idx / (ny() * nz()), (idx / nz()) % ny(), idx % nz()};
  }

  /// #N by 3 rest positions: (i lx, (j − (ny−1)/2) ly, (k − (nz−1)/2) lz); face A centred on 0.
  const Positions& rest() const { return rest_; }
  const std::vector<StraightSpring>& straightSprings() const { return straight_; }
  const std::vector<AngularSpring>& angularSprings() const { return angular_; }

  /// Masses of the cross-section i (face A is i = 0, face B is i = nx−1), in (j, k) order.
  std::vector<int> face(int i) const;

  /// The solvers' force scale [N]: the tension of the stiffest straight spring at 100 % strain,
  /// 2 (μ + λ/2) max(l_b l_c). Gradient tolerances are relative to it, so they do not depend on
  /// the units or the stiffness of the material.
  double forceScale() const;

  /// Rest length of the volume along x, (nx−1) lx.
  double length() const { return (nx() - 1) * spacing()[0]; }

 private:
  explicit Lattice(const LatticeSettings& s) : settings_(s) {}
  LatticeSettings settings_;
  Positions rest_;
  std::vector<StraightSpring> straight_;
  std::vector<AngularSpring> angular_;
};

}  // namespace defvol
