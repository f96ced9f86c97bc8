#include "sim/hyperelastic_law.h"

#include <Eigen/LU>
#include <cmath>
#include <limits>

namespace defvol {

using Eigen::Matrix3d;

const char* toString(FemLaw law) {
  return law == FemLaw::kNeoHookean ? "neo-hookean" : "stvk";
}

Result<FemLaw> femLawFromString(const std::string& name) {
  if (name == "neo-hookean")
    return FemLaw::kNeoHookean;
  if (name == "stvk")
    return FemLaw::kStVenantKirchhoff;
  return Error{"unknown material law '" + name + "'; expected 'neo-hookean' or 'stvk'"};
}

namespace {

double stVenantKirchhoff(const Material& m, const Matrix3d& F, Matrix3d* P, Matrix9d* A) {
  const Matrix3d E = 0.5 * (F.transpose() * F - Matrix3d::Identity());
  const double tr = E.trace();
  const Matrix3d S = m.lambda * tr * Matrix3d::Identity() + 2.0 * m.mu * E;
  if (P)
    *P = F * S;
  if (A) {
    // A_ijkl = δ_ik S_jl + λ F_ij F_kl + μ (F Fᵀ)_ik δ_jl + μ F_il F_kj.
    const Matrix3d B = F * F.transpose();
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j)
        for (int k = 0; k < 3; ++k)
          for (int l = 0; l < 3; ++l) {
            double a = m.lambda * F(i, j) * F(k, l) + m.mu * F(i, l) * F(k, j);
            if (i == k)
              a += S(j, l);
            if (j == l)
              a += m.mu * B(i, k);
            (*A)(3 * i + j, 3 * k + l) = a;
          }
  }
  return m.mu * E.squaredNorm() + 0.5 * m.lambda * tr * tr;
}

double neoHookean(const Material& m, const Matrix3d& F, Matrix3d* P, Matrix9d* A) {
  const double J = F.determinant();
  if (!(J > 0.0))
    return std::numeric_limits<double>::infinity();
  const double log_j = std::log(J);
  if (P || A) {
    const Matrix3d G = F.inverse().transpose();  // ∂J/∂F = J G
    if (P)
      *P = m.mu * F + (m.lambda * log_j - m.mu) * G;
    if (A) {
      // A_ijkl = μ δ_ik δ_jl + λ G_ij G_kl + (μ − λ ln J) G_il G_kj.
      const double c = m.mu - m.lambda * log_j;
      for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j)
          for (int k = 0; k < 3; ++k)
            for (int l = 0; l < 3; ++l) {
              double a = m.lambda * G(i, j) * G(k, l) + c * G(i, l) * G(k, j);
              if (i == k && j == l)
                a += m.mu;
              (*A)(3 * i + j, 3 * k + l) = a;
            }
    }
  }
  return 0.5 * m.mu * (F.squaredNorm() - 3.0) - m.mu * log_j + 0.5 * m.lambda * log_j * log_j;
}

}  // namespace

double energyDensity(FemLaw law, const Material& material, const Matrix3d& F, Matrix3d* P,
                     Matrix9d* A) {
  return law == FemLaw::kNeoHookean ? neoHookean(material, F, P, A)
                                    : stVenantKirchhoff(material, F, P, A);
}

}  // namespace defvol
