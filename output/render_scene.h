#pragma once
// From a scenario to what the renderer draws: its obstacles (the same meshes and primitives the
// collision world holds), the camera (the scenario's, or framed on the scene), and the sizes
// of labels.
#include <optional>
#include <vector>

#include "render/camera.h"
#include "render/scene.h"
#include "render/scene_renderer.h"
#include "scenario/scenario.h"

namespace defvol {

/// The obstacle that is the floor, if any: a thin axis-aligned box under every other obstacle
/// whose footprint holds all of theirs (cable_frame's ground). It is drawn in the ground's
/// colour with the ground grid on its top.
std::optional<size_t> floorObstacle(const Scenario& scenario);

/// Obstacle i's mesh in the world (primitives tessellated).
render::SceneMesh obstacleMesh(const Scenario& scenario, size_t i);

/// Every obstacle of the scenario, in file order, with its colour and opacity.
std::vector<render::SceneObstacle> sceneObstacles(const Scenario& scenario);

/// The scenario's camera, or one framed on the bounds from the front left and above.
///   aspect  width / height of the image (or panel) it is for
render::CameraView sceneCamera(const Scenario& scenario, const Eigen::AlignedBox3d& bounds,
                               double aspect);

/// The view of the scene for an image of w × h: bounds of the obstacles (and marks) and states,
/// the scenario's camera or one framed on them, the ground at the floor obstacle's top or under
/// everything.
///   states  each #N by 3 world positions
render::View sceneView(const Scenario& scenario, const std::vector<render::SceneObstacle>& drawn,
                       const std::vector<Positions>& states, int width, int height);

/// Marks for a shapes scenario's constraint set, drawn like obstacles: a grey clamp over every
/// face whose masses are all held, and an arrow onto every other fixed mass, pointing along its
/// displacement from rest (the poke).
///   X  #N by 3 positions of the shape (the held masses' targets)
std::vector<render::SceneObstacle> constraintMarks(const Lattice& lattice, const ShapeCase& shape);

/// The lattice as the renderer sees it: its grid and rest positions.
render::BodyGrid bodyGrid(const Lattice& lattice);

/// Sets what one drawn state shows: X (#N by 3, world) and, when the view colours strain
/// (strain_range > 0), the signed strain at each mass (solve/shape_checks.h massStrain).
void setDrawnShape(const Lattice& lattice, const Positions& X, double strain_range,
                   render::LatticeDrawing& drawing);

/// Label pixel size for an image of this height.
int labelFont(int height);

}  // namespace defvol
