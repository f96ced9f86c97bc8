#pragma once
// Sampling strategy: deformations laid along a workspace corridor (corridor_fraction). The
// constraint and pose that put the pipe along a route — half the time centred where the route
// squeezes through (a hole, a slot) — with noise scaled by the room there; for an anchored object
// face B on its route. Where a route is too narrow for the section at any roll, the section's
// width is turned onto the opening's long axis. Also the route tools the end shapes' straddling
// placements use (end_shapes.h).
#include <optional>
#include <utility>

#include "planning/configuration.h"
#include "planning/corridor/corridor_guide.h"
#include "planning/planning_context.h"
#include "planning/samplers/sampling_draws.h"

namespace defvol {

/// A deformation laid along a route, and how far its placements may stray from where it lies.
struct LaidDeformation {
  Configuration configuration;
  double sigma = 0.0;        ///< [m] per axis
  double sigma_angle = 0.0;  ///< [rad]
};

class CorridorLaying {
 public:
  ///   guide      at least one route; it, ctx and draws outlive this
  ///   wide_axis  the section's wider axis in face A's frame
  CorridorLaying(const CorridorGuide& guide, const PlanningContext& ctx, SamplingDraws& draws,
                 const Eigen::Vector3d& wide_axis);

  /// A deformation along a random route (face B's for an anchored object), or nullopt outside
  /// the bounds.
  std::optional<LaidDeformation> lay();

  const CorridorGuide::Route& randomRoute();
  /// Position and angle noise for a point of a route with this much room [m].
  std::pair<double, double> noiseFor(double room) const;
  /// A roll about the unit axis x for a placement whose section's wide axis is now `wide`:
  /// uniform, or where the route at s is too narrow for any roll, onto the opening's long axis
  /// (either way round) turned by N(0, σ_angle²).
  double rollAt(const CorridorGuide::Route& route, double s, const Eigen::Vector3d& x,
                const Eigen::Vector3d& wide, double sigma_angle);

 private:
  std::optional<LaidDeformation> alongCorridor();
  std::optional<LaidDeformation> alongFaceBCorridor();
  /// Arc length on the route: where it squeezes half the time, uniform otherwise.
  double randomArc(const Corridor& corridor);

  const CorridorGuide& guide_;
  const PlanningContext& ctx_;
  SamplingDraws& draws_;
  Eigen::Vector3d wide_axis_;
};

}  // namespace defvol
