#include "planning/samplers/sampling_draws.h"

namespace defvol {

// Two or three draws in one call's arguments would be drawn in the compiler's order of
// evaluation, which C++ leaves unspecified (GCC goes right to left, clang left to right): the
// same seed gave another path under clang. These draw one by one, last argument first, the
// order GCC used when the stored paths (tests/test_path_hash.cpp) were planned.
double SamplingDraws::narrowArc(const Corridor& corridor) {
  const double v = rng_.uniform01();
  const double u = rng_.uniform01();
  return corridor.narrowArc(u, v);
}

Eigen::Vector3d SamplingDraws::gaussianVector() {
  const double z = rng_.gaussian01();
  const double y = rng_.gaussian01();
  const double x = rng_.gaussian01();
  return {x, y, z};
}

Eigen::Vector3d SamplingDraws::turned(const Eigen::Vector3d& v, double sigma_angle) {
  const Eigen::Vector3d axis = gaussianVector();
  if (axis.norm() < 1e-12)
    return v;
  return Eigen::AngleAxisd(rng_.gaussian(0.0, sigma_angle), axis.normalized()) * v;
}

Eigen::Vector3d SamplingDraws::slanted(const Eigen::Vector3d& dir, double angle) {
  const Eigen::Vector3d v = gaussianVector();
  Eigen::Vector3d axis = v - v.dot(dir) * dir;
  if (axis.norm() < 1e-9)
    axis = dir.unitOrthogonal();
  return Eigen::AngleAxisd(angle, axis.normalized()) * dir;
}

Eigen::Isometry3d SamplingDraws::poseNear(const Eigen::Isometry3d& pose, double sigma,
                                          double sigma_angle) {
  Eigen::Isometry3d out = pose;
  for (int a = 0; a < 3; ++a)
    out.translation()[a] += rng_.gaussian(0.0, sigma);
  Eigen::Vector3d axis = gaussianVector();
  if (axis.norm() < 1e-12)
    axis = Eigen::Vector3d::UnitZ();
  out.linear() =
      Eigen::AngleAxisd(rng_.gaussian(0.0, sigma_angle), axis.normalized()) * pose.linear();
  return out;
}

}  // namespace defvol
