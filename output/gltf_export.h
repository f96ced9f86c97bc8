#pragma once
// A path as one binary glTF 2.0 file (.glb): the obstacles as static meshes with their colours
// and opacity, the lattice's surface in every frame, and an animation that shows frame k from
// k / fps seconds on. Plain data in, bytes out; the container is written by tinygltf.
// docs/formats.md "glTF (.glb)" says why the frames are nodes whose scale steps between 0 and 1
// rather than morph targets.
#include <Eigen/Core>
#include <string>
#include <vector>

#include "core/result.h"
#include "render/scene.h"

namespace defvol {

/// A static mesh of the scene, in defvol's world (+Z up, metres).
struct GltfObstacle {
  std::string name;                             ///< the node's and mesh's name ("" allowed)
  render::SceneMesh mesh;                       ///< V, N #V by 3; F #F by 3, counter-clockwise
  Eigen::Vector3f colour{0.62f, 0.67f, 0.74f};  ///< sRGB 0–1
  float opacity = 1.0f;                         ///< below 1: blended and drawn from both sides
};

/// The lattice's surface in each frame; one topology for all of them.
struct GltfSurfaceFrames {
  Eigen::MatrixX3i F;               ///< #F by 3 vertex indices, counter-clockwise outside
  std::vector<Eigen::MatrixX3f> V;  ///< per frame #V by 3 positions [m], world (+Z up)
  std::vector<Eigen::MatrixX3f> N;  ///< per frame #V by 3 unit normals
  std::vector<Eigen::MatrixX3f> C;  ///< per frame #V by 3 sRGB 0–1 colours, or empty
  Eigen::Vector3f colour{0.85f, 0.42f, 0.13f};  ///< sRGB 0–1, when C is empty
};

struct GltfScene {
  std::vector<GltfObstacle> obstacles;
  GltfSurfaceFrames surface;
  double fps = 30.0;  ///< frames per second of the time line
};

/// The .glb file's bytes. The same scene gives the same bytes. Positions and normals are turned
/// from +Z up to glTF's +Y up in the data, (x, y, z) -> (x, z, -y); colours from sRGB to the
/// linear values glTF stores. Errors (no frames, frames of different sizes, a non-finite
/// position, a file over glTF's 4 GiB) say what and how to fix.
Result<std::string> glbBytes(const GltfScene& scene);

/// glbBytes written to path whole (core/atomic_file.h), or an error and no file.
Status writeGlb(const GltfScene& scene, const std::string& path);

}  // namespace defvol
