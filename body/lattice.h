#pragma once
// The spring lattice (paper §2.2, docs/model.md "The lattice"): immutable rest geometry, springs
// and their constants, and the energy terms of the body, built once from LatticeSettings. A shape
// is just positions (see Positions).

#include <Eigen/Core>
#include <array>
#include <memory>
#include <string>
#include <vector>

#include "body/fem_mesh.h"
#include "body/hyperelastic_law.h"
#include "body/material.h"
#include "core/result.h"
#include "geometry/points.h"

namespace defvol {

/// #N by 3 point-mass positions, one row per mass in index order. Row-major so that the flat
/// 3N vector (x0 y0 z0 x1 ...) used by the solvers is a view of the same memory.
using Positions = Points;

inline Eigen::Map<Eigen::VectorXd> flat(Positions& x) {
  return Eigen::Map<Eigen::VectorXd>(x.data(), x.size());
}
inline Eigen::Map<const Eigen::VectorXd> flat(const Positions& x) {
  return Eigen::Map<const Eigen::VectorXd>(x.data(), x.size());
}

/// Which angles carry Eq. 10's angular springs.
enum class AngularSpringSet {
  /// The paper's: at each mass, one angle per axis pair, between its springs to the +a and +b
  /// neighbours, constant ½ lx ly lz μ. Nothing measures the angle between a spring arriving
  /// from −a and the cross-section it arrives at, so a cross-section can turn against it at no
  /// angular cost: on cells shorter along the pipe than across it (the cable refined to 63×3×3)
  /// a bend folds into a few hinged stations at half the energy of the smooth bend (README
  /// "Model").
  kPaper,
  /// Two opposite quadrants at each mass, (+a, +b) and (−a, −b), half the constant each: every
  /// cell face then has two diagonal corners held, the same energy for every uniform shear (and
  /// so the same rest stiffness), and the Hessian the same envelope as the paper's. (All four
  /// quadrants at a quarter each gave the same shapes on the cable at 2.7× the cost per
  /// minimization: twice the springs and a wider envelope.)
  kOppositeQuadrants,
};

/// How Eq. 11's extra term, (c² − ζ)/(1 − c²) where c² > ζ, is weighted.
enum class ExtraBending {
  /// As printed: in joules with no factor, whatever the material and the cell size.
  kPaper,
  /// Times β × the angular spring's own constant (½ lx ly lz μ, or its half): an energy
  /// density integrated over the cell, like every other term, so it keeps its weight when the
  /// lattice is refined. Less its tangent at ζ, so that the energy is C¹ there:
  /// β k ((c² − ζ)/(1 − c²) − (c² − ζ)/(1 − ζ)) = β k (c² − ζ)²/((1 − ζ)(1 − c²)).
  kScaled,
};

/// Which energy the lattice's shape minimizes (docs/model.md "Which model").
enum class EnergyModel {
  /// The paper's springs, Eq. 7, 10 and 11 (with the variants above).
  kSprings,
  /// Finite elements over the lattice's hull with a hyperelastic law (fem_energy.h): the energy
  /// of the solid the lattice draws.
  kFem,
};

/// The default cap on a lattice's masses.
constexpr long long kDefaultMaxMasses = 1'000'000;

/// The springs' knobs (spring_model.h): their energy under EnergyModel::kSprings. (The springs'
/// geometry is built for every model: the curvature limit and the initial guess use it.)
struct SpringSettings {
  double zeta = 0.5;  ///< ζ in Eq. 11: c² above it adds the extra bending energy; 0 ≤ ζ < 1
  AngularSpringSet angular_springs = AngularSpringSet::kOppositeQuadrants;  ///< Eq. 10's angles
  ExtraBending extra_bending = ExtraBending::kScaled;  ///< Eq. 11's weight and form
  double extra_bending_factor = 1.0;  ///< β of ExtraBending::kScaled (dimensionless), ≥ 0

  /// The paper's springs exactly: its angular spring set and Eq. 11 in bare joules.
  static SpringSettings paper();
  /// 0 ≤ ζ < 1 and a finite β ≥ 0.
  Status validate() const;
};

/// The finite elements' knobs (fem_model.h), used under EnergyModel::kFem.
struct FemSettings {
  FemLaw law = FemLaw::kNeoHookean;
  FemElementKind element = FemElementKind::kQuadratic;  ///< how cells group into elements
};

struct LatticeSettings {
  std::array<int, 3> dims{21, 3, 3};                ///< masses along x (the pipe), y, z; each ≥ 2
  std::array<double, 3> spacing{0.05, 0.05, 0.05};  ///< rest spring lengths lx, ly, lz [m]
  Material material{};                              ///< Lamé constants
  EnergyModel energy_model = EnergyModel::kSprings;  ///< which of the two below is the energy
  SpringSettings springs{};
  FemSettings fem{};
  /// Lattice::create refuses more masses than this (scenario key caps.masses, --max-masses):
  /// at 9 million the solver's set-up ran out of memory after 6 GB.
  long long max_masses = kDefaultMaxMasses;

  /// The paper's model exactly: its angular spring set and Eq. 11 in bare joules.
  static LatticeSettings paper();
  /// Sets the model by name, keeping everything else: "springs" (or its older name "default":
  /// opposite quadrants, scaled smooth Eq. 11 with β = 1), "paper" (the springs as paper()) or
  /// "fem" (finite elements with `law`).
  Status setModel(const std::string& name);
  /// The model's name as setModel takes it ("default" for the default springs, as reports have
  /// always said), or "custom" for springs whose terms match neither.
  std::string modelName() const;
  /// Whether the model takes a material law (FemSettings::law): the finite elements alone.
  bool hasLaw() const { return energy_model == EnergyModel::kFem; }
  /// Sets the finite elements' law by name ("neo-hookean", "stvk"); an error naming `option`
  /// when the model is not the finite elements, which alone have a law.
  Status setLaw(const std::string& name, const std::string& option);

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

/// Eq. 10 + 11 at mass p between the springs to a = p + s e_α and b = p + s e_β (α < β, s = 1,
/// or also −1 for AngularSpringSet::kOppositeQuadrants):
/// E = k c² + [c² > ζ] k_extra f(c²), c = cos of the angle; k = ½ lx ly lz μ for the paper's
/// set, half of it per quadrant otherwise; f and k_extra = 1 J as in the paper's Eq. 11, or
/// its smooth form and β·k when scaled (see AngularSpringSet, ExtraBending).
struct AngularSpring {
  int p, a, b;
  int axis_a, axis_b;
  double k;
  double k_extra;  ///< [J]
};

/// The numeric ranges Lattice::create accepts: spacings [m] and the springs' stiffness scale,
/// 2 (μ + λ/2) max(l_b l_c) / min(l) [N/m], both far inside what a double represents.
constexpr double kMinSpacing = 1e-6, kMaxSpacing = 1e4;
constexpr double kMinStiffness = 1e-100, kMaxStiffness = 1e100;
/// Why the spacings [m] are outside [kMinSpacing, kMaxSpacing], or Ok.
Status checkSpacingRange(const std::array<double, 3>& spacing);
/// Why the material's stiffness scale on this spacing is outside [kMinStiffness, kMaxStiffness]
/// (and by what factor to change Young's modulus), or Ok. Assumes a valid spacing.
Status checkStiffnessRange(const LatticeSettings& settings);

/// The springs of a lattice, built once and shared by its copies and its spring model.
struct LatticeSprings {
  std::vector<StraightSpring> straight;
  std::vector<AngularSpring> angular;
};

class ElasticModel;
class EnergyTerm;

class Lattice {
 public:
  /// Validates the settings: every dimension ≥ 2, finite positive spacing within [kMinSpacing,
  /// kMaxSpacing], a valid material (see materialFromLame) whose stiffness scale lies within
  /// [kMinStiffness, kMaxStiffness], 0 ≤ ζ < 1.
  static Result<Lattice> create(const LatticeSettings& settings);

  const LatticeSettings& settings() const { return settings_; }
  int nx() const { return settings_.dims[0]; }
  int ny() const { return settings_.dims[1]; }
  int nz() const { return settings_.dims[2]; }
  int massCount() const { return nx() * ny() * nz(); }
  double zeta() const { return settings_.springs.zeta; }
  /// Eq. 11 in its smooth form (ExtraBending::kScaled) rather than the paper's.
  bool smoothExtraBending() const {
    return settings_.springs.extra_bending == ExtraBending::kScaled;
  }
  const std::array<double, 3>& spacing() const { return settings_.spacing; }

  /// The lattice's index (docs/model.md): idx(i,j,k) = (i*ny + j)*nz + k.
  int index(int i, int j, int k) const { return (i * ny() + j) * nz() + k; }
  std::array<int, 3> coords(int idx) const {
    return {idx / (ny() * nz()), (idx / nz()) % ny(), idx % nz()};
  }

  /// #N by 3 rest positions: (i lx, (j − (ny−1)/2) ly, (k − (nz−1)/2) lz); face A centred on 0.
  const Positions& rest() const { return rest_; }
  /// The springs, built for every model: the curvature limit and the initial guess use their
  /// geometry.
  const std::vector<StraightSpring>& straightSprings() const { return springs_->straight; }
  const std::vector<AngularSpring>& angularSprings() const { return springs_->angular; }
  /// The body's elasticity, the model the settings name (springs or finite elements).
  const ElasticModel& elastic() const { return *elastic_; }
  /// The terms whose sum is the body's energy (energy.h), the elastic model first.
  const std::vector<std::shared_ptr<const EnergyTerm>>& energyTerms() const { return terms_; }

  /// The cells, the boxes between 8 neighbouring masses: cell (i, j, k), i < nx−1, j < ny−1,
  /// k < nz−1, is row (i (ny−1) + j)(nz−1) + k, its corners the masses (i+di, j+dj, k+dk) in the
  /// order di, dj, dk ∈ {0, 1} (dk fastest).
  CellCorners cells() const;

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
  // Immutable, shared by copies.
  std::shared_ptr<const LatticeSprings> springs_;
  std::shared_ptr<const ElasticModel> elastic_;
  std::vector<std::shared_ptr<const EnergyTerm>> terms_;
};

}  // namespace defvol
