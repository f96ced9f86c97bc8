#pragma once
// From a scenario to what the renderer draws: its obstacles (the same meshes and primitives the
// collision world holds), the camera (the scenario's, or framed on the scene), and the sizes
// of labels.
#include <vector>

#include "app/scenario.h"
#include "render/camera.h"
#include "render/scene.h"

namespace defvol::app {

/// Every obstacle of the scenario, in file order, with its colour and opacity.
std::vector<render::SceneObstacle> sceneObstacles(const Scenario& scenario);

/// The scenario's camera, or one framed on the bounds from the front left and above.
///   aspect  width / height of the image (or panel) it is for
render::CameraView sceneCamera(const Scenario& scenario, const Eigen::AlignedBox3d& bounds,
                               double aspect);

/// Marks for a shapes scenario's constraint set, drawn like obstacles: a grey clamp over every
/// face whose masses are all held, and an arrow onto every other fixed mass, pointing along its
/// displacement from rest (the poke).
///   X  #N by 3 positions of the shape (the held masses' targets)
std::vector<render::SceneObstacle> constraintMarks(const Lattice& lattice, const ShapeCase& shape);

/// Label pixel size for an image of this height.
int labelFont(int height);

}  // namespace defvol::app
