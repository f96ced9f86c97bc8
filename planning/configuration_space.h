#pragma once
// The OMPL state space of configurations, and conversions both ways.
//
// Anchored object: compound { B's centre R³ (weight 1), B's axis angles (θ, φ) R² (weight L/2) }.
// Free object: compound { face A's pose SE(3) (weight 1; inside it, rotation weight L),
//                         B's centre R³ (weight 1), (θ, φ) R² (weight L/2) }.
// L is the pipe's rest length. The weights turn every component into metres of mass motion:
// turning face A by a radians moves the far end by about L·a, and turning B's axis by a bends
// the pipe so that its middle moves by about L·a/2 (a heuristic, used for nearest neighbours
// and path length; the local planner bounds mass motion exactly).
// States are sampled by our own sampler, seeded per run (OMPL's default samplers draw from a
// process-wide seed sequence, so a second run in one process would not repeat the first).
#include <ompl/base/StateSpace.h>

#include <cstdint>
#include <optional>

#include "body/lattice.h"
#include "planning/configuration.h"

namespace defvol {

class ConfigurationSpace {
 public:
  ConfigurationSpace(const Lattice& lattice, const Bounds& bounds,
                     std::optional<Eigen::Isometry3d> anchor, std::uint64_t seed);

  const ompl::base::StateSpacePtr& space() const { return space_; }
  bool anchored() const { return anchor_.has_value(); }
  double length() const { return length_; }  ///< the pipe's rest length L [m]
  const Bounds& bounds() const { return bounds_; }

  Configuration configuration(const ompl::base::State* state) const;
  void setState(const Configuration& c, ompl::base::State* state) const;
  /// The state's coordinates (5 anchored, 12 free: constraint, position, quaternion w x y z),
  /// exactly: a key for motion records.
  std::vector<double> key(const ompl::base::State* state) const;

 private:
  std::optional<Eigen::Isometry3d> anchor_;
  Bounds bounds_;
  double length_ = 0.0;
  ompl::base::StateSpacePtr space_;
};

}  // namespace defvol
