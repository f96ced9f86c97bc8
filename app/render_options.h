#pragma once
// Command-line overrides of a scenario's `render:` section, shared by render, run and figures;
// and where the shipped scenarios are.
#include <CLI/CLI.hpp>
#include <string>

#include "render/scene_renderer.h"
#include "scenario/scenario.h"

namespace defvol::app {

struct RenderFlags {
  int frames = 0, snapshots = 0, width = 0, height = 0;  ///< 0: the scenario's
  std::string style;                                     ///< "" or overlay or panels
  bool strain_colours = false;
  bool no_frames = false, no_video = false;
  std::string gltf;  ///< "" or the .glb to write (render and run)
  int samples = 4;
  bool no_shadows = false;
};

/// The renderer's settings from the flags.
render::RendererSettings rendererSettings(const RenderFlags& flags);

void addRenderFlags(CLI::App& cmd, RenderFlags& flags, bool frames);

/// --gltf's file, checked before any work: it must end in .glb and not be a folder. Ok for "".
Status checkGltfTarget(const std::string& path);

/// The scenario's render options with the flags that were given applied.
RenderOptions applyRenderFlags(RenderOptions options, const RenderFlags& flags);

/// The folder of the shipped scenarios: beside an installed binary (../share/defvol/scenarios),
/// else the source tree's (DEFVOL_SOURCE_DIR at build time). "" when neither exists.
std::string shippedScenarioDir();

}  // namespace defvol::app
