#pragma once
// A planned path's frames as a glTF scene (gltf_export.h): the scenario's obstacles as the
// renderer draws them, and the lattice's surface in each frame, strain-coloured when asked.
#include <vector>

#include "output/gltf_export.h"
#include "scenario/scenario.h"

namespace defvol {

/// The scene of `frames` (resamplePath's states, the same ones the PNG frames show).
///   frames        each #N by 3 world positions
///   strain_range  > 0: per-vertex strain colours saturating at ±strain_range (colour_map.h)
///   fps           frames per second of the time line
GltfScene pathGltfScene(const Scenario& scenario, const Lattice& lattice,
                        const std::vector<Positions>& frames, double strain_range, double fps);

}  // namespace defvol
