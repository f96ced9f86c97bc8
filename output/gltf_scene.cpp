#include "output/gltf_scene.h"

#include "output/render_scene.h"
#include "render/colour_map.h"
#include "render/lattice_surface.h"
#include "solve/shape_checks.h"

namespace defvol {

namespace {

/// Each surface vertex takes the strain colour of the mass it sits on, as in the renderer.
///   X  #N by 3 positions
///   returns #V by 3 sRGB colours
Eigen::MatrixX3f strainColours(const Lattice& lattice, const render::LatticeSurface& surface,
                               const Positions& X, double range) {
  const Eigen::VectorXd e = massStrain(lattice, X);
  Eigen::MatrixX3f C(Eigen::Index(surface.mass.size()), 3);
  for (Eigen::Index i = 0; i < C.rows(); ++i)
    C.row(i) = render::strainColour(e[surface.mass[size_t(i)]], range).transpose();
  return C;
}

}  // namespace

GltfScene pathGltfScene(const Scenario& sc, const Lattice& lattice,
                        const std::vector<Positions>& frames, double strain_range, double fps) {
  GltfScene scene;
  scene.fps = fps;
  const std::vector<render::SceneObstacle> drawn = sceneObstacles(sc);
  for (size_t i = 0; i < drawn.size(); ++i)
    scene.obstacles.push_back(
        {sc.obstacles[i].name, drawn[i].mesh, drawn[i].colour, drawn[i].opacity});
  const render::LatticeSurface surface = render::latticeSurface(bodyGrid(lattice));
  GltfSurfaceFrames& f = scene.surface;
  f.F = surface.F;
  f.colour = render::LatticeDrawing{}.colour;
  for (const Positions& X : frames) {
    Eigen::MatrixX3f V, N;
    render::surfaceGeometry(surface, X, V, N);
    f.V.push_back(std::move(V));
    f.N.push_back(std::move(N));
    if (strain_range > 0.0)
      f.C.push_back(strainColours(lattice, surface, X, strain_range));
  }
  return scene;
}

}  // namespace defvol
