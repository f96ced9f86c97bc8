#include "sim/material.h"

#include <cmath>
#include <cstdio>
#include <string>

namespace defvol {

namespace {
std::string str(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}
}  // namespace

Result<Material> materialFromYoungPoisson(double youngs_modulus, double poisson_ratio) {
  const double e = youngs_modulus;
  const double nu = poisson_ratio;
  if (!std::isfinite(e) || e <= 0.0) {
    return Error{"Young's modulus E must be a finite positive number of pascals, got " + str(e)};
  }
  if (!std::isfinite(nu) || nu <= -1.0 || nu >= 0.5) {
    return Error{"Poisson's ratio nu must lie strictly between -1 and 0.5, got " + str(nu) +
                 " (0.5 is an incompressible material, which a spring lattice cannot represent)"};
  }
  return Material{e * nu / ((1.0 + nu) * (1.0 - 2.0 * nu)), e / (2.0 * (1.0 + nu))};
}

Result<Material> materialFromLame(double lambda, double mu) {
  if (!std::isfinite(lambda) || !std::isfinite(mu)) {
    return Error{"Lame constants must be finite, got lambda=" + str(lambda) + " mu=" + str(mu)};
  }
  if (mu <= 0.0) {
    return Error{"shear modulus mu must be positive, got " + str(mu)};
  }
  if (lambda + 2.0 * mu / 3.0 <= 0.0) {
    return Error{"bulk modulus lambda + 2 mu / 3 must be positive, got lambda=" + str(lambda) +
                 " mu=" + str(mu)};
  }
  return Material{lambda, mu};
}

}  // namespace defvol
