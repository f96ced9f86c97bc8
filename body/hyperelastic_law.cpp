#include "body/hyperelastic_law.h"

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

double stVenantKirchhoff(const Material& m, const Matrix3d& F, Matrix3d* P) {
  const Matrix3d E = 0.5 * (F.transpose() * F - Matrix3d::Identity());
  const double tr = E.trace();
  const Matrix3d S = m.lambda * tr * Matrix3d::Identity() + 2.0 * m.mu * E;
  if (P)
    *P = F * S;
  return m.mu * E.squaredNorm() + 0.5 * m.lambda * tr * tr;
}

double neoHookean(const Material& m, const Matrix3d& F, Matrix3d* P) {
  const double J = F.determinant();
  if (!(J > 0.0))
    return std::numeric_limits<double>::infinity();
  const double log_j = std::log(J);
  if (P) {
    const Matrix3d G = F.inverse().transpose();  // ∂J/∂F = J G
    *P = m.mu * F + (m.lambda * log_j - m.mu) * G;
  }
  return 0.5 * m.mu * (F.squaredNorm() - 3.0) - m.mu * log_j + 0.5 * m.lambda * log_j * log_j;
}

}  // namespace

double energyDensity(FemLaw law, const Material& material, const Matrix3d& F, Matrix3d* P) {
  return law == FemLaw::kNeoHookean ? neoHookean(material, F, P)
                                    : stVenantKirchhoff(material, F, P);
}

}  // namespace defvol
