#pragma once
// The sampler of roadmap nodes (OMPL's ValidStateSampler): where the physics meets the search.
// Each call yields one collision-free placement of a valid equilibrium shape. This file picks the
// strategy and counts; each strategy is a file of samplers/ (OMPL's base/samplers/). A new
// deformation is one of
// - uniform: a random constraint, minimized once (the paper's sampling), then N rigid placements
//   of it, uniform or, for bridge_fraction of them, by the bridge test (narrow passages);
// - laid along a workspace corridor (corridor_fraction; corridor/): the constraint and
//   pose that put the pipe along the route, half the time centred where the route squeezes
//   through (a hole, a slot), with noise scaled by the room there; placed near where it was laid;
// - near an end (end_shape_fraction, anchored objects): the start's or the goal's constraint
//   with noise, minimized;
// - an end shape (end_shape_fraction, free objects): the start's or the goal's own equilibrium,
//   placed N times (samplers/end_shapes.h) — half of them straddling a narrow point of a route with
//   the shape's axis along the route (a pipe proposed end-on into a hole), a quarter slid along its
//   own axis from its own end pose (the way a pipe that ends in a tunnel comes out of it) — so that
//   the rigid edges between placements of one shape (quasi_static_prm.h) make a rigid-body roadmap
//   for it.
// Where a route is too narrow for the section at any roll (a flat strip through a slot), laid
// and straddling placements are rolled so that the section's width lies along the opening.
// For an anchored object the corridors are face B's, and a laid deformation puts B on the route.
#include <ompl/base/ValidStateSampler.h>
#include <ompl/util/RandomNumbers.h>

#include <optional>

#include "planning/configuration_space.h"
#include "planning/corridor/corridor_guide.h"
#include "planning/planning_context.h"
#include "planning/samplers/corridor_laying.h"
#include "planning/samplers/sampling_draws.h"

namespace defvol {

class DeformationSampler : public ompl::base::ValidStateSampler {
 public:
  ///   counts  where the sampler counts its draws (shared by the samplers a plan allocates);
  ///           must outlive the sampler
  ///   guide   the corridors, or nullptr (none found, or turned off); must outlive the sampler
  DeformationSampler(const ompl::base::SpaceInformation* si, const ConfigurationSpace& space,
                     PlanningContext& ctx, SamplingCounts& counts, std::uint32_t seed,
                     const CorridorGuide* guide = nullptr);
  /// One collision-free placement of a valid deformation, or false after a few failed tries
  /// (PRM then checks its termination condition and asks again).
  bool sample(ompl::base::State* state) override;
  /// Not used by PRM; samples near by pulling a sample towards `near`.
  bool sampleNear(ompl::base::State* state, const ompl::base::State* near,
                  double distance) override;

 private:
  enum class Kind { kUniform, kLaid, kEndShape };
  bool newDeformation();
  /// The constraint of a new deformation by the strategy the draw r picks, or nullopt (a laid
  /// or near-end sample outside the bounds); sets kind_ and what the placements need.
  std::optional<PipeConstraint> drawConstraint(double r, ompl::base::State* scratch);
  /// A placement for the current deformation by its kind's strategy, or nullopt.
  std::optional<Eigen::Isometry3d> placement(ompl::base::State* state);
  Eigen::Isometry3d uniformPose(ompl::base::State* scratch);

  const ConfigurationSpace& space_;
  PlanningContext& ctx_;
  SamplingCounts& counts_;
  ompl::base::StateSamplerPtr uniform_;
  PipeConstraint current_;
  Positions current_shape_;  ///< the deformation's shape, placed N times
  int placements_left_ = 0;
  Kind kind_ = Kind::kUniform;
  Eigen::Isometry3d end_pose_;           ///< an end shape's own pose (the start's or the goal's)
  Eigen::Vector3d wide_axis_;            ///< the section's wider axis, in face A's frame
  std::optional<LaidDeformation> laid_;  ///< set while the deformation was laid
  ompl::RNG rng_;
  SamplingDraws draws_{rng_};
  std::optional<CorridorLaying> laying_;  ///< with a guide of at least one route
};

}  // namespace defvol
