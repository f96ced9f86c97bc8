#include "body/material.h"

#include <cmath>
#include <string>

namespace defvol {

Result<Material> materialFromYoungPoisson(double youngs_modulus, double poisson_ratio) {
  const double e = youngs_modulus;
  const double nu = poisson_ratio;
  if (!std::isfinite(e) || e <= 0.0) {
    return Error{"Young's modulus E must be a finite positive number of pascals, got " +
                 formatNumber(e)};
  }
  if (!std::isfinite(nu) || nu <= -1.0 || nu >= 0.5) {
    return Error{"Poisson's ratio nu must lie strictly between -1 and 0.5, got " +
                 formatNumber(nu) +
                 " (0.5 is an incompressible material, which a spring lattice cannot represent)"};
  }
  return Material{e * nu / ((1.0 + nu) * (1.0 - 2.0 * nu)), e / (2.0 * (1.0 + nu))};
}

Result<Material> materialFromLame(double lambda, double mu) {
  if (!std::isfinite(lambda) || !std::isfinite(mu)) {
    return Error{"Lame constants must be finite, got lambda=" + formatNumber(lambda) +
                 " mu=" + formatNumber(mu)};
  }
  if (mu <= 0.0) {
    return Error{"shear modulus mu must be positive, got " + formatNumber(mu)};
  }
  if (lambda + 2.0 * mu / 3.0 <= 0.0) {
    return Error{"bulk modulus lambda + 2 mu / 3 must be positive, got lambda=" +
                 formatNumber(lambda) + " mu=" + formatNumber(mu)};
  }
  return Material{lambda, mu};
}

}  // namespace defvol
