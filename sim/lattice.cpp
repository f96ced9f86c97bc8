#include "sim/lattice.h"

#include <algorithm>
#include <cmath>
#include <string>

namespace defvol {

std::array<double, 3> LatticeSettings::spacingForSize(const std::array<int, 3>& dims,
                                                      const std::array<double, 3>& size) {
  std::array<double, 3> s{};
  for (int a = 0; a < 3; ++a)
    s[a] = dims[a] > 1 ? size[a] / (dims[a] - 1) : size[a];
  return s;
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
  if (static_cast<long long>(s.dims[0]) * s.dims[1] * s.dims[2] > 10'000'000) {
    return Error{"lattice has more than 10 million masses; use fewer masses per axis"};
  }
  if (auto m = materialFromLame(s.material.lambda, s.material.mu); !m)
    return m.error();
  if (!std::isfinite(s.zeta) || s.zeta < 0.0 || s.zeta >= 1.0) {
    return Error{
        "zeta must satisfy 0 <= zeta < 1 (it is a threshold on cos^2 of a spring angle), got " +
        formatNumber(s.zeta)};
  }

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
  const double k_angular = 0.5 * l[0] * l[1] * l[2] * mu;
  for (int p = 0; p < n; ++p) {
    const auto c = lat.coords(p);
    bool has[3];
    for (int a = 0; a < 3; ++a) {
      has[a] = c[a] + 1 < s.dims[a];
      if (!has[a])
        continue;
      const double lb = l[(a + 1) % 3], lc = l[(a + 2) % 3];
      lat.straight_.push_back({p, p + stride[a], a, l[a], (lb * lc / l[a]) * (mu + 0.5 * lam)});
    }
    for (int a = 0; a < 3; ++a)
      for (int b = a + 1; b < 3; ++b)
        if (has[a] && has[b])
          lat.angular_.push_back({p, p + stride[a], p + stride[b], a, b, k_angular});
  }
  return lat;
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
