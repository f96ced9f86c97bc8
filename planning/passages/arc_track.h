#pragma once
// The pipe laid on a circle: its centre line an arc of one curvature in one plane, its
// constraint solved from the arc in closed form, its pose anywhere along the circle. A shape
// that fits a passage as a circle fits it passes by a rigid motion — turning about the
// circle's axis (the pipe follows itself round the circle, each of its points where the one
// ahead was) or moving along the axis — so one equilibrium serves the whole passage.
//
// Why a circle: a clamped elastic rod whose ends lie on a circular arc with the arc's tangents
// is in equilibrium as that arc (constant moment, no end force), so the minimized shape is the
// arc laid, up to the lattice's stretch; any other curve is only approximated.
#include <Eigen/Geometry>

#include "planning/configuration.h"

namespace defvol {

/// A circle through p, tangent to t there.
struct ArcTrack {
  Eigen::Vector3d p = Eigen::Vector3d::Zero();
  Eigen::Vector3d t = Eigen::Vector3d::UnitX();  ///< unit tangent at p
  Eigen::Vector3d n = Eigen::Vector3d::UnitZ();  ///< unit normal of the circle's plane, ⊥ t
  double kappa = 0.0;                            ///< curvature [1/m]; 0 is the line through p
  /// Which axis of face A's frame is the plane's normal: 2 (z; the pipe bends in its x-y plane,
  /// towards +y) or 1 (y; it bends in its x-z plane, towards +z).
  int normal_axis = 2;

  /// The point and the unit tangent at arc length σ from p (σ < 0 behind p).
  Eigen::Vector3d at(double sigma) const;
  Eigen::Vector3d tangent(double sigma) const;
};

/// The constraint of a pipe of length L bent on an arc of curvature κ in face A's x-y plane
/// (normal_axis 2) or x-z plane (normal_axis 1): face B at the arc's end, turned by κL.
PipeConstraint arcConstraint(double kappa, double length, int normal_axis);

/// The configuration with the pipe on the track, face A at arc length sigma_a from p and face B
/// at sigma_a + length: face A's x axis along the circle, its z along the track's n
/// (normal_axis 2) or its y against it (normal_axis 1, so that the pipe bends towards +z).
Configuration onArc(const ArcTrack& track, double sigma_a, double length);

}  // namespace defvol
