#pragma once
// Rendering a planned path or a scenario's shapes into files: animation frames, the snapshot
// figure, and an MP4 when ffmpeg is installed. docs/formats.md "Frames and figures".
#include <atomic>
#include <functional>
#include <string>
#include <vector>

#include "output/dense_path.h"
#include "render/image.h"
#include "render/png_io.h"
#include "render/scene_renderer.h"
#include "scenario/scenario.h"

namespace defvol {

/// One state of a figure, with its label (panels) and extra marks (clamps, arrows).
struct FigureState {
  Positions X;  ///< #N by 3 world positions
  std::string label;
};

struct FigureSpec {
  std::vector<FigureState> states;
  RenderOptions::SnapshotStyle style = RenderOptions::SnapshotStyle::kOverlay;
  int width = 1280, height = 720;
  double strain_range = 0.0;                 ///< > 0: strain colours and a legend
  std::string caption;                       ///< along the bottom edge ("" for none)
  bool number_states = true;                 ///< overlay: a number beside each state's free end
  std::vector<render::SceneObstacle> marks;  ///< drawn with the obstacles
};

/// Draws the figure: panels side by side (all with one camera, framed on every state) or the
/// states overlaid, earlier ones fainter. Empty when the renderer cannot make the image
/// (renderer.lastError() says why).
render::Image drawFigure(render::SceneRenderer& renderer, const Scenario& scenario,
                         const Lattice& lattice, const FigureSpec& spec);

/// The frame rate of the MP4 and of the glTF time line: frame k is shown at k / 30 s.
inline constexpr int kFramesPerSecond = 30;

/// How frames are stored: zlib level 2 (frames are many: speed over the last 10 % of size), no
/// filter, RGB (render/png_io.h says why).
inline render::PngOptions framePngOptions() {
  render::PngOptions png;
  png.compression = 2;
  return png;
}

struct FramesSpec {
  int frames = 120;
  int width = 1280, height = 720;
  double strain_range = 0.0;
  bool video = true;  ///< an MP4 through ffmpeg when it is on PATH
  render::PngOptions png = framePngOptions();
  /// PNG encoders beside the drawing (render/ordered_png_writer.h): -1 one per core, 0 none
  /// (each frame encoded and written before the next is drawn). The bytes are the same for any.
  int encoder_threads = -1;
  std::function<void(int done, int total)> progress;
  /// Polled between frames: when it turns true the frames written so far are removed and the
  /// call fails with kFramesInterrupted (optional).
  const std::atomic<bool>* stop = nullptr;
};

/// writeFrames' error when `stop` turned true.
inline constexpr const char* kFramesInterrupted =
    "interrupted (SIGINT or SIGTERM): the frames written were removed";

struct FramesSummary {
  int written = 0;
  ResampleStats resample;
  std::string video;       ///< the MP4's path, or "" when there is none
  std::string video_note;  ///< why not, when there is none
  double seconds = 0.0;
};

/// frames/frame_0000.png onwards in out (stale frame files and animation.mp4 from an earlier run
/// are removed first), and animation.mp4 beside them when ffmpeg is installed. All the frames or
/// none: on an error or `stop` the frames written are removed.
///   frames  the resampled states (resamplePath), each #N by 3 world positions
Result<FramesSummary> writeFrames(render::SceneRenderer& renderer, const Scenario& scenario,
                                  const Lattice& lattice, const std::vector<Positions>& frames,
                                  const FramesSpec& spec, const std::string& out);

/// The bounds of the scenario's obstacles and the given states.
Eigen::AlignedBox3d figureBounds(const Scenario& scenario, const std::vector<Positions>& states);

}  // namespace defvol
