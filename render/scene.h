#pragma once
// What the renderer draws, as plain data in world coordinates (z up): obstacle meshes with their
// look, and lattice states. Built by the caller from a scenario; render/ knows no scenario files.
#include <Eigen/Geometry>
#include <vector>

#include "geometry/points.h"
#include "geometry/triangle_mesh.h"

namespace defvol::render {

/// A drawable triangle mesh with per-vertex normals.
struct SceneMesh {
  Eigen::MatrixX3f V;  ///< #V by 3 positions [m], world
  Eigen::MatrixX3f N;  ///< #V by 3 unit normals
  Eigen::MatrixX3i F;  ///< #F by 3 vertex indices, counter-clockwise seen from outside
};

/// Flat-shaded (each triangle its own normal): the right look for machined parts and boxes.
/// The mesh is scaled per axis, then posed.
SceneMesh flatMesh(const TriangleMesh& mesh, const Eigen::Isometry3d& pose,
                   const Eigen::Vector3d& scale = Eigen::Vector3d::Ones());
SceneMesh boxMesh(const Eigen::Vector3d& size, const Eigen::Isometry3d& pose);
/// Smooth sphere (UV, 32 × 16).
SceneMesh sphereMesh(double radius, const Eigen::Isometry3d& pose);
/// Capped cylinder along the pose's z, centred on its origin, smooth sides, flat caps.
SceneMesh cylinderMesh(double radius, double height, const Eigen::Isometry3d& pose);

/// An arrow from tail to tip: a shaft of the given radius and a cone head 2.5 times as wide.
SceneMesh arrowMesh(const Eigen::Vector3d& tail, const Eigen::Vector3d& tip, double radius);

struct SceneObstacle {
  SceneMesh mesh;
  Eigen::Vector3f colour{0.62f, 0.67f, 0.74f};  ///< sRGB 0–1
  float opacity = 1.0f;                         ///< below 1: drawn see-through, casts no shadow
  /// False for what nothing can lie under (a floor slab): it is left out of the shadow pass,
  /// which then covers far fewer texels.
  bool casts_shadow = true;
};

/// One state of the lattice to draw.
struct LatticeDrawing {
  Points X;  ///< #N by 3 positions of the body's points (BodyGrid), world
  /// #N values, one per point, coloured when the view has a strain_range (the strain); empty
  /// when it has none.
  Eigen::VectorXd values;
  Eigen::Vector3f colour{0.85f, 0.42f, 0.13f};  ///< sRGB 0–1, unless strain colours are on
  float opacity = 1.0f;
};

/// The bounding box of the obstacles and the given lattice states.
Eigen::AlignedBox3d sceneBounds(const std::vector<SceneObstacle>& obstacles,
                                const std::vector<const Points*>& states);

}  // namespace defvol::render
