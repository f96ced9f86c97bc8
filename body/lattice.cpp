#include "body/lattice.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "body/elastic_model.h"

namespace defvol {

std::array<double, 3> LatticeSettings::spacingForSize(const std::array<int, 3>& dims,
                                                      const std::array<double, 3>& size) {
  std::array<double, 3> s{};
  for (int a = 0; a < 3; ++a)
    s[a] = dims[a] > 1 ? size[a] / (dims[a] - 1) : size[a];
  return s;
}

SpringSettings SpringSettings::paper() {
  SpringSettings s;
  s.angular_springs = AngularSpringSet::kPaper;
  s.extra_bending = ExtraBending::kPaper;
  return s;
}

Status SpringSettings::validate() const {
  if (!std::isfinite(zeta) || zeta < 0.0 || zeta >= 1.0) {
    return Error{
        "zeta must satisfy 0 <= zeta < 1 (it is a threshold on cos^2 of a spring angle), got " +
        formatNumber(zeta)};
  }
  if (!std::isfinite(extra_bending_factor) || extra_bending_factor < 0.0) {
    return Error{
        "the extra bending factor (beta of Eq. 11's scaled term) must be finite and >= 0, got " +
        formatNumber(extra_bending_factor)};
  }
  return Ok{};
}

LatticeSettings LatticeSettings::paper() {
  LatticeSettings s;
  s.springs = SpringSettings::paper();
  return s;
}

Status LatticeSettings::setModel(const std::string& name) {
  if (name == "fem") {
    energy_model = EnergyModel::kFem;
    return Ok{};
  }
  const SpringSettings defaults;
  const SpringSettings& m = name == "paper" ? SpringSettings::paper() : defaults;
  if (name != "paper" && name != "default" && name != "springs")
    return Error{"unknown model '" + name + "'; expected 'springs', 'paper' or 'fem'"};
  energy_model = EnergyModel::kSprings;
  springs.angular_springs = m.angular_springs;
  springs.extra_bending = m.extra_bending;
  springs.extra_bending_factor = m.extra_bending_factor;
  return Ok{};
}

Status LatticeSettings::setLaw(const std::string& name, const std::string& option) {
  if (!hasLaw())
    return Error{option +
                 ": a material law needs the finite elements (--model fem, or model: fem in the "
                 "scenario)"};
  const Result<FemLaw> law = femLawFromString(name);
  if (!law)
    return Error{option + ": " + law.error().message};
  fem.law = law.value();
  return Ok{};
}

std::string LatticeSettings::modelName() const {
  if (energy_model == EnergyModel::kFem)
    return "fem";
  for (const char* name : {"default", "paper"}) {
    const SpringSettings m =
        std::string(name) == "paper" ? SpringSettings::paper() : SpringSettings{};
    if (springs.angular_springs == m.angular_springs && springs.extra_bending == m.extra_bending &&
        springs.extra_bending_factor == m.extra_bending_factor)
      return name;
  }
  return "custom";
}

Status checkSpacingRange(const std::array<double, 3>& spacing) {
  const auto [lo, hi] = std::minmax({spacing[0], spacing[1], spacing[2]});
  if (lo >= kMinSpacing && hi <= kMaxSpacing)
    return Ok{};
  return Error{"lattice spacing " + formatNumber(lo < kMinSpacing ? lo : hi) + " m is outside " +
               formatNumber(kMinSpacing) + " to " + formatNumber(kMaxSpacing) +
               " m; give the size or spacing in metres"};
}

Status checkStiffnessRange(const LatticeSettings& s) {
  // Newton's Hessian and the stability analysis square the springs' stiffnesses: past about
  // 1e150 N/m they overflow (E = 1e200 Pa on the default lattice threw from the eigensolver),
  // and near 1e-300 they are denormal and every operation crawls. The caps leave fifty orders of
  // magnitude either side.
  const double lo = std::min({s.spacing[0], s.spacing[1], s.spacing[2]});
  const double area = std::max(
      {s.spacing[1] * s.spacing[2], s.spacing[0] * s.spacing[2], s.spacing[0] * s.spacing[1]});
  const double stiffness = 2.0 * (s.material.mu + 0.5 * s.material.lambda) * area / lo;
  if (stiffness >= kMinStiffness && stiffness <= kMaxStiffness)
    return Ok{};
  const bool stiff = !(stiffness < kMinStiffness);
  const double factor = stiff ? stiffness / kMaxStiffness : kMinStiffness / stiffness;
  return Error{"the material is too " + std::string(stiff ? "stiff" : "soft") +
               " for double precision on this lattice: its spring stiffness scale 2(mu + " +
               "lambda/2) x area / spacing is " + formatNumber(stiffness) +
               " N/m, and minimization needs " + formatNumber(kMinStiffness) + " to " +
               formatNumber(kMaxStiffness) + " N/m; " + (stiff ? "divide" : "multiply") +
               " Young's modulus (or lambda and mu) by at least " + formatNumber(factor)};
}

Result<Lattice> Lattice::create(const LatticeSettings& s) {
  static const char* kAxis = "xyz";
  for (int a = 0; a < 3; ++a) {
    if (s.dims[a] < 2) {
      return Error{std::string("lattice dimension along ") + kAxis[a] +
                   " must be at least 2, got " + std::to_string(s.dims[a]) +
                   " (a lattice needs two masses per axis to have cells)"};
    }
    if (!std::isfinite(s.spacing[a]) || s.spacing[a] <= 0.0) {
      return Error{std::string("lattice spacing (or size) along ") + kAxis[a] +
                   " must be a finite positive length in metres, got " +
                   formatNumber(s.spacing[a])};
    }
  }
  if (const long long masses = static_cast<long long>(s.dims[0]) * s.dims[1] * s.dims[2];
      masses > s.max_masses) {
    return Error{"lattice has " + std::to_string(masses) + " masses, above the cap of " +
                 std::to_string(s.max_masses) +
                 "; use fewer masses per axis, or raise the cap (scenario key caps.masses, "
                 "option --max-masses)"};
  }
  if (auto m = materialFromLame(s.material.lambda, s.material.mu); !m)
    return m.error();
  if (Status ok = checkSpacingRange(s.spacing); !ok)
    return ok.error();
  if (Status ok = checkStiffnessRange(s); !ok)
    return ok.error();
  if (Status ok = s.springs.validate(); !ok)
    return ok.error();

  Lattice lat(s);
  const auto& l = s.spacing;
  const double lam = s.material.lambda;
  const double mu = s.material.mu;
  const int n = lat.massCount();

  lat.rest_.resize(n, 3);
  for (int i = 0; i < lat.nx(); ++i)
    for (int j = 0; j < lat.ny(); ++j)
      for (int k = 0; k < lat.nz(); ++k) {
        lat.rest_.row(lat.index(i, j, k)) << i * l[0], (j - 0.5 * (lat.ny() - 1)) * l[1],
            (k - 0.5 * (lat.nz() - 1)) * l[2];
      }

  const int stride[3] = {lat.ny() * lat.nz(), lat.nz(), 1};
  const bool opposite = s.springs.angular_springs == AngularSpringSet::kOppositeQuadrants;
  // Each of the two quadrants carries half: an interior mass then holds the paper's one
  // constant, and a uniform shear (both quadrants' c² equal) has the paper's energy.
  const double k_angular = 0.5 * l[0] * l[1] * l[2] * mu * (opposite ? 0.5 : 1.0);
  const double k_extra = s.springs.extra_bending == ExtraBending::kPaper
                             ? 1.0
                             : s.springs.extra_bending_factor * k_angular;
  auto springs = std::make_shared<LatticeSprings>();
  for (int p = 0; p < n; ++p) {
    const auto c = lat.coords(p);
    bool ahead[3], behind[3];  // a neighbour at +e_a, at −e_a
    for (int a = 0; a < 3; ++a) {
      ahead[a] = c[a] + 1 < s.dims[a];
      behind[a] = c[a] > 0;
      if (!ahead[a])
        continue;
      const double lb = l[(a + 1) % 3], lc = l[(a + 2) % 3];
      springs->straight.push_back({p, p + stride[a], a, l[a], (lb * lc / l[a]) * (mu + 0.5 * lam)});
    }
    for (int a = 0; a < 3; ++a)
      for (int b = a + 1; b < 3; ++b) {
        if (ahead[a] && ahead[b])
          springs->angular.push_back({p, p + stride[a], p + stride[b], a, b, k_angular, k_extra});
        if (opposite && behind[a] && behind[b])
          springs->angular.push_back({p, p - stride[a], p - stride[b], a, b, k_angular, k_extra});
      }
  }
  lat.springs_ = std::move(springs);
  lat.elastic_ = makeElasticModel(s, lat.springs_);
  // The body's energy: the sum of these terms (a new term is one more line here).
  lat.terms_ = {lat.elastic_};
  return lat;
}

CellCorners Lattice::cells() const {
  CellCorners out((nx() - 1) * (ny() - 1) * (nz() - 1), 8);
  Eigen::Index row = 0;
  for (int i = 0; i + 1 < nx(); ++i)
    for (int j = 0; j + 1 < ny(); ++j)
      for (int k = 0; k + 1 < nz(); ++k, ++row) {
        int n = 0;
        for (int di = 0; di < 2; ++di)
          for (int dj = 0; dj < 2; ++dj)
            for (int dk = 0; dk < 2; ++dk)
              out(row, n++) = index(i + di, j + dj, k + dk);
      }
  return out;
}

std::vector<int> Lattice::face(int i) const {
  std::vector<int> out;
  out.reserve(ny() * nz());
  for (int j = 0; j < ny(); ++j)
    for (int k = 0; k < nz(); ++k)
      out.push_back(index(i, j, k));
  return out;
}

double Lattice::forceScale() const {
  const auto& l = spacing();
  const double area = std::max({l[1] * l[2], l[0] * l[2], l[0] * l[1]});
  return 2.0 * (settings_.material.mu + 0.5 * settings_.material.lambda) * area;
}

}  // namespace defvol
