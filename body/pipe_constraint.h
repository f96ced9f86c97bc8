#pragma once
// The pipe's manipulation constraint (paper §4.1, docs/model.md "Constraints"): face A held at its
// rest positions; face B a rigid copy of its rest cross-section centred at (x, y, z) and rotated by
// R_B = Rz(θ)·Ry(−φ), so that B's axis is (cos φ cos θ, cos φ sin θ, sin φ), with no roll.

#include <Eigen/Geometry>

#include "body/fixed_masses.h"

namespace defvol {

struct PipeConstraint {
  double x = 0.0, y = 0.0, z = 0.0;  ///< centre of face B in face A's frame [m]
  double theta = 0.0;                ///< yaw of B's axis [rad]
  double phi = 0.0;                  ///< pitch of B's axis, positive towards +z [rad]

  /// The undeformed pipe: ((nx−1) lx, 0, 0, 0, 0).
  static PipeConstraint rest(const Lattice& lattice) { return {lattice.length(), 0, 0, 0, 0}; }

  Eigen::Vector3d centre() const { return {x, y, z}; }
  /// R_B = Rz(θ)·Ry(−φ).
  Eigen::Matrix3d rotation() const;
  /// B's outward axis, R_B e_x.
  Eigen::Vector3d axis() const { return rotation().col(0); }
  /// Face B's frame in face A's: centred on (x, y, z), turned by R_B.
  Eigen::Isometry3d faceB() const;
  /// The constraint that puts face B's centre at `centre` with its outward axis along the unit
  /// `axis`, both in face A's frame.
  static PipeConstraint pointing(const Eigen::Vector3d& centre, const Eigen::Vector3d& axis);
  /// The constraint that puts face B's centre and axis where `face_b` has them, with face A at
  /// `face_a` (both in one frame; B's roll about its axis is the constraint's own, none).
  static PipeConstraint between(const Eigen::Isometry3d& face_a, const Eigen::Isometry3d& face_b);

  /// Finite values, and face B's centre not on face A's.
  Status validate(const Lattice& lattice) const;
  /// Faces A (i = 0) and B (i = nx−1), targets as above.
  FixedMasses fixedMasses(const Lattice& lattice) const;
};

}  // namespace defvol
