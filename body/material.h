#pragma once
// Linear elastic material (paper §2.1): the Lamé constants λ and μ, in pascals.

#include "core/result.h"

namespace defvol {

struct Material {
  double lambda = 0.0;  ///< first Lamé constant λ [Pa]
  double mu = 0.0;      ///< shear modulus μ [Pa]
};

/// From Young's modulus E > 0 [Pa] and Poisson's ratio -1 < ν < 0.5:
/// λ = Eν/((1+ν)(1−2ν)), μ = E/(2(1+ν)).
Result<Material> materialFromYoungPoisson(double youngs_modulus, double poisson_ratio);

/// From the Lamé constants directly: μ > 0 and a positive bulk modulus λ + 2μ/3 > 0.
Result<Material> materialFromLame(double lambda, double mu);

}  // namespace defvol
