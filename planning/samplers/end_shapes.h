#pragma once
// Sampling strategies at the ends of the query (end_shape_fraction).
// - Free objects: the start's or the goal's own equilibrium placed N times — half of them
//   straddling a narrow point of a route with the shape's axis along the route (a pipe proposed
//   end-on into a hole), a quarter slid along its own axis from its own end pose (the way a pipe
//   that ends in a tunnel comes out of it) — so that the rigid edges between placements of one
//   shape (quasi_static_prm.h) make a rigid-body roadmap for it.
// - Anchored objects: the start's or the goal's constraint with noise, minimized (nearAnEnd).
#include <optional>

#include "planning/planning_context.h"
#include "planning/samplers/corridor_laying.h"
#include "planning/samplers/sampling_draws.h"

namespace defvol {

/// The shape of `constraint` straddling a narrow point of a random route, its chord along the
/// route (at a slant half the time, slid along it half the time), or nullopt outside the bounds.
///   wide_axis  the section's wider axis in face A's frame
std::optional<Eigen::Isometry3d> straddlingNarrowPoint(CorridorLaying& laying,
                                                       const PlanningContext& ctx,
                                                       SamplingDraws& draws,
                                                       const PipeConstraint& constraint,
                                                       const Eigen::Vector3d& wide_axis);

/// The end shape of `constraint` at its own end pose, slid along its chord by up to one and a
/// half chords either way, or nullopt outside the bounds.
std::optional<Eigen::Isometry3d> slidAlongOwnAxis(const PlanningContext& ctx, SamplingDraws& draws,
                                                  const PipeConstraint& constraint,
                                                  const Eigen::Isometry3d& end_pose);

/// Anchored objects: the start's or the goal's constraint moved by N(0, (5 % of the length)²)
/// per coordinate of face B and turned by N(0, (10°)²) per angle, or nullopt outside the
/// bounds. An end in a pocket (a cable in its clips) leaves it by a thin set of motions; these
/// samples find them where uniform ones are too sparse.
std::optional<PipeConstraint> nearAnEnd(const PlanningContext& ctx, SamplingDraws& draws);

}  // namespace defvol
