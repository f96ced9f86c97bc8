#pragma once
// The random draws the node sampler's strategies share, over the sampler's one generator: Gaussian
// vectors, turns and slants of a direction, a pose moved a little, a narrow point of a route. Each
// draws one number per statement, in a fixed order (see the .cpp), so that a seed gives the same
// roadmap under every compiler.
#include <ompl/util/RandomNumbers.h>

#include <Eigen/Geometry>

#include "planning/corridor/corridor.h"

namespace defvol {

class SamplingDraws {
 public:
  explicit SamplingDraws(ompl::RNG& rng) : rng_(rng) {}
  ompl::RNG& rng() { return rng_; }

  /// Three standard normal draws.
  Eigen::Vector3d gaussianVector();
  /// v turned by N(0, σ_angle²) about a random axis.
  Eigen::Vector3d turned(const Eigen::Vector3d& v, double sigma_angle);
  /// dir (a unit vector) turned by `angle` about a random axis across it.
  Eigen::Vector3d slanted(const Eigen::Vector3d& dir, double angle);
  /// pose moved by N(0, σ²) per axis and turned by N(0, σ_angle²) about a random axis.
  Eigen::Isometry3d poseNear(const Eigen::Isometry3d& pose, double sigma, double sigma_angle);
  /// A point of the corridor's narrow stretch (Corridor::narrowArc).
  double narrowArc(const Corridor& corridor);

 private:
  ompl::RNG& rng_;
};

}  // namespace defvol
