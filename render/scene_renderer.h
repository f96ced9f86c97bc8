#pragma once
// The scene in OpenGL 3.3 core: obstacles, lattice states (the outer surface, smooth normals,
// lattice lines, plain or strain colours), a ground grid that fades out, a directional key light
// with a shadow map plus a sky/ground hemisphere fill and a soft specular, and anti-aliasing by
// a multisample framebuffer resolved with glBlitFramebuffer before glReadPixels. Semi-transparent
// lattice states (earlier snapshots) draw their nearest layer only, blended back to front;
// see-through obstacles blend every layer so that holes inside them show.
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/result.h"
#include "render/camera.h"
#include "render/gl_context.h"
#include "render/image.h"
#include "render/lattice_surface.h"
#include "render/scene.h"

namespace defvol::render {

struct RendererSettings {
  int samples = 4;         ///< MSAA samples (1: none); clamped to what the driver offers
  bool shadows = true;     ///< the key light casts shadows (one extra depth pass)
  int shadow_size = 2048;  ///< shadow map side [texels]
};

struct View {
  CameraView camera;
  int width = 1280, height = 720;
  /// The scene's extent: the depth range, the shadow map and the ground are fitted to it. Keep
  /// it fixed over an animation so that nothing but the lattice moves.
  Eigen::AlignedBox3d bounds{Eigen::Vector3d(-1, -1, -1), Eigen::Vector3d(1, 1, 1)};
  bool ground = true;  ///< a grid plane under the scene
  /// Its height [m]; none: just under the bounds. Obstacle faces lying at this height facing up
  /// (a floor slab's top) get the grid too.
  std::optional<double> ground_height;
  double grid_spacing = 0.0;  ///< [m]; 0: a round number near a fifteenth of the scene's size
  /// > 0: lattices coloured by their states' values (signed strain), saturating at
  /// ±strain_range (colour_map.h).
  double strain_range = 0.0;
  bool lattice_lines = true;  ///< the lattice's springs drawn as thin lines on its surface
};

struct RenderTimings {
  double draw = 0.0;      ///< issuing and finishing the draws [s]
  double readback = 0.0;  ///< resolve, glReadPixels and the row flip [s]
};

class SceneRenderer {
 public:
  /// Makes its own headless context (gl_context.h) unless given one.
  static Result<std::unique_ptr<SceneRenderer>> create(
      const RendererSettings& settings = {}, std::unique_ptr<GlContext> context = nullptr);
  ~SceneRenderer();
  SceneRenderer(const SceneRenderer&) = delete;
  SceneRenderer& operator=(const SceneRenderer&) = delete;

  /// Uploads the obstacles once; they stay until replaced.
  void setObstacles(const std::vector<SceneObstacle>& obstacles);
  /// The body whose states render() draws (its surface topology is built here).
  void setBody(const BodyGrid& body);

  /// Draws the obstacles and the given states of the body (setBody first when any). An
  /// empty image when the driver cannot make a framebuffer of that size (see lastError()).
  ///   states  each #N by 3 world positions with its colour and opacity
  Image render(const View& view, const std::vector<LatticeDrawing>& states);
  /// The same into an image whose buffer is reused (animation frames: no allocation per frame).
  void render(const View& view, const std::vector<LatticeDrawing>& states, Image& out);

  const RenderTimings& lastTimings() const { return timings_; }
  /// Why the last render() gave an empty image ("" when it did not).
  const std::string& lastError() const { return error_; }
  /// The context's description and the MSAA samples in use.
  std::string description() const;
  int samples() const;

 private:
  struct Impl;
  explicit SceneRenderer(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
  RenderTimings timings_;
  std::string error_;
};

/// A round grid spacing (1, 2 or 5 × 10^k) near a fifteenth of the box's larger horizontal side.
double niceGridSpacing(const Eigen::AlignedBox3d& bounds);

}  // namespace defvol::render
