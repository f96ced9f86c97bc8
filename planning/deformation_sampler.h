#pragma once
// The sampler of roadmap nodes (OMPL's ValidStateSampler): where the physics meets the search.
// Each call yields one collision-free placement of a valid equilibrium shape. A new deformation
// is one of
// - uniform: a random constraint, minimized once (the paper's sampling), then N rigid placements
//   of it, uniform or, for bridge_fraction of them, by the bridge test (narrow passages);
// - laid along a workspace corridor (corridor_fraction; corridor/): the constraint and
//   pose that put the pipe along the route, half the time centred where the route squeezes
//   through (a hole, a slot), with noise scaled by the room there; placed near where it was laid;
// - near an end (end_shape_fraction, anchored objects): the start's or the goal's constraint
//   with noise, minimized;
// - an end shape (end_shape_fraction, free objects): the start's or the goal's own equilibrium,
//   placed N times — half of them straddling a narrow point of a route with the shape's axis
//   along the route (a pipe proposed end-on into a hole), a quarter slid along its own axis
//   from its own end pose (the way a pipe that ends in a tunnel comes out of it) — so that the
//   rigid edges between placements of one shape (quasi_static_prm.h) make a rigid-body roadmap
//   for it.
// Where a route is too narrow for the section at any roll (a flat strip through a slot), laid
// and straddling placements are rolled so that the section's width lies along the opening.
// For an anchored object the corridors are face B's, and a laid deformation puts B on the route.
#include <ompl/base/ValidStateSampler.h>
#include <ompl/util/RandomNumbers.h>

#include <optional>

#include "planning/configuration_space.h"
#include "planning/corridor/corridor_guide.h"
#include "planning/corridor/pipe_laying.h"
#include "planning/planning_context.h"

namespace defvol {

class DeformationSampler : public ompl::base::ValidStateSampler {
 public:
  ///   guide  the corridors, or nullptr (none found, or turned off); must outlive the sampler
  DeformationSampler(const ompl::base::SpaceInformation* si, const ConfigurationSpace& space,
                     PlanningContext& ctx, std::uint32_t seed,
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
  /// A constraint and pose laid along a route, or nullopt outside the bounds.
  std::optional<Configuration> alongCorridor();
  std::optional<Configuration> alongFaceBCorridor();
  /// Anchored objects: the start's or the goal's constraint moved by N(0, (5 % of the length)²)
  /// per coordinate of face B and turned by N(0, (10°)²) per angle, or nullopt outside the
  /// bounds. An end in a pocket (a cable in its clips) leaves it by a thin set of motions; these
  /// samples find them where uniform ones are too sparse.
  std::optional<PipeConstraint> nearAnEnd();
  /// dir (a unit vector) turned by `angle` about a random axis across it.
  Eigen::Vector3d slanted(const Eigen::Vector3d& dir, double angle);
  /// The current shape straddling a narrow point of a route, its chord along the route.
  std::optional<Eigen::Isometry3d> straddlingNarrowPoint();
  /// The current end shape at its own end pose, slid along its chord.
  std::optional<Eigen::Isometry3d> slidAlongOwnAxis();
  /// A roll about the unit axis x for a placement whose section's wide axis is now `wide`:
  /// uniform, or where the route at s is too narrow for any roll, onto the opening's long axis
  /// (either way round) turned by N(0, σ_angle²).
  double rollAt(const CorridorGuide::Route& route, double s, const Eigen::Vector3d& x,
                const Eigen::Vector3d& wide, double sigma_angle);
  Eigen::Isometry3d uniformPose(ompl::base::State* scratch);
  /// pose moved by N(0, σ²) per axis and turned by N(0, σ_angle²) about a random axis.
  Eigen::Isometry3d poseNear(const Eigen::Isometry3d& pose, double sigma, double sigma_angle);
  /// v turned by N(0, σ_angle²) about a random axis.
  Eigen::Vector3d turned(const Eigen::Vector3d& v, double sigma_angle);
  /// Position and angle noise for a point of a route with this much room [m].
  std::pair<double, double> noiseFor(double room) const;
  const CorridorGuide::Route& randomRoute();
  /// Arc length on the route: where it squeezes half the time, uniform otherwise.
  double randomArc(const Corridor& corridor);
  /// A point of the corridor's narrow stretch, and a vector of three standard normal draws,
  /// drawn in a fixed order (see the .cpp).
  double narrowArc(const Corridor& corridor);
  Eigen::Vector3d gaussianVector();

  const ConfigurationSpace& space_;
  PlanningContext& ctx_;
  ompl::base::StateSamplerPtr uniform_;
  PipeConstraint current_;
  Positions current_shape_;  ///< the deformation's shape, placed N times
  int placements_left_ = 0;
  Kind kind_ = Kind::kUniform;
  Eigen::Isometry3d end_pose_;  ///< an end shape's own pose (the start's or the goal's)
  Eigen::Vector3d wide_axis_;   ///< the section's wider axis, in face A's frame
  const CorridorGuide* guide_;
  std::optional<Eigen::Isometry3d> laid_pose_;  ///< set while the deformation was laid
  double laid_sigma_ = 0.0, laid_sigma_angle_ = 0.0;
  ompl::RNG rng_;
};

}  // namespace defvol
