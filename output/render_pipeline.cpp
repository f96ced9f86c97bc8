#include "output/render_pipeline.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <thread>

#include "body/elastic_model.h"
#include "core/external_program.h"
#include "core/stopwatch.h"
#include "core/subprocess.h"
#include "output/render_scene.h"
#include "render/colour_map.h"
#include "render/figure.h"
#include "render/ordered_png_writer.h"
#include "render/png_io.h"
#include "render/text.h"

namespace defvol {

namespace fs = std::filesystem;

namespace {

std::vector<const Positions*> pointers(const std::vector<Positions>& states) {
  std::vector<const Positions*> p;
  for (const Positions& X : states)
    p.push_back(&X);
  return p;
}

/// Face B's centre: the mean of the last cross-section's masses.
Eigen::Vector3d freeEnd(const Lattice& lattice, const Positions& X) {
  Eigen::Vector3d c = Eigen::Vector3d::Zero();
  const std::vector<int> face = lattice.face(lattice.nx() - 1);
  for (int m : face)
    c += X.row(m).transpose();
  return c / double(face.size());
}

// The legend names the strain the colours show, in the elastic model's measure.
std::string strainTitle(const Lattice& lattice) {
  return lattice.elastic().strainName();
}

}  // namespace

Eigen::AlignedBox3d figureBounds(const Scenario& sc, const std::vector<Positions>& states) {
  std::vector<render::SceneObstacle> obstacles = sceneObstacles(sc);
  return render::sceneBounds(obstacles, pointers(states));
}

namespace {

/// The panels style: one panel per state, all with one camera framed on every state, laid out
/// in what the legend (a column on the right) and the caption (a band along the bottom) leave.
render::Image drawPanels(render::SceneRenderer& renderer, const Scenario& sc,
                         const Lattice& lattice, const FigureSpec& spec, render::View view,
                         int font) {
  const Eigen::AlignedBox3d bounds = view.bounds;
  // The content's on-screen aspect, from a camera framed on it at the figure's aspect.
  const render::Projection proj(view.camera, spec.width, spec.height, bounds);
  Eigen::AlignedBox2d screen;
  for (int k = 0; k < 8; ++k) {
    Eigen::Vector2d px;
    if (proj.toPixel(bounds.corner(static_cast<Eigen::AlignedBox3d::CornerType>(k)), &px))
      screen.extend(px);
  }
  const double aspect = screen.isEmpty()
                            ? 1.6
                            : std::max(0.1, screen.sizes().x() / std::max(1.0, screen.sizes().y()));
  const std::string title = strainTitle(lattice);
  const int legend_w =
      spec.strain_range > 0.0
          ? render::strainLegendWidth(spec.strain_range, font, spec.width, title) + font
          : 0;
  const int caption_h =
      spec.caption.empty() ? 0 : render::captionHeight(spec.caption, spec.width, font);
  const int area_w = std::max(16, spec.width - legend_w);
  const int area_h = std::max(16, spec.height - caption_h);
  const int n = static_cast<int>(spec.states.size());
  const render::PanelLayout layout = render::panelLayout(n, area_w, area_h, aspect);
  view.width = layout.panel_width;
  view.height = layout.panel_height;
  view.camera = sceneCamera(sc, bounds, double(view.width) / double(view.height));
  std::vector<render::Image> panels;
  std::vector<std::string> labels;
  for (const FigureState& s : spec.states) {
    render::LatticeDrawing d;
    setDrawnShape(lattice, s.X, view.strain_range, d);
    panels.push_back(renderer.render(view, {d}));
    if (panels.back().empty())
      return {};
    labels.push_back(s.label);
  }
  const render::Image grid = render::composePanels(panels, layout, area_w, area_h, labels, font);
  render::Image figure(spec.width, spec.height, {255, 255, 255, 255});
  render::blit(grid, figure, 0, 0);
  return figure;
}

/// The overlay style: every state in one image, earlier ones fainter, numbered at their free
/// ends when asked.
render::Image drawOverlay(render::SceneRenderer& renderer, const Lattice& lattice,
                          const FigureSpec& spec, const render::View& view, int font) {
  const int n = static_cast<int>(spec.states.size());
  std::vector<render::LatticeDrawing> drawings;
  for (int i = 0; i < n; ++i) {
    render::LatticeDrawing d;
    setDrawnShape(lattice, spec.states[size_t(i)].X, view.strain_range, d);
    // Earlier states fainter: opacity from 0.22 up to 1 for the last.
    const double t = n > 1 ? double(i) / (n - 1) : 1.0;
    d.opacity = static_cast<float>(i == n - 1 ? 1.0 : 0.22 + 0.5 * t);
    drawings.push_back(std::move(d));
  }
  render::Image figure = renderer.render(view, drawings);
  if (figure.empty() || !spec.number_states || n < 2)
    return figure;
  const render::Projection proj(view.camera, view.width, view.height, view.bounds);
  for (int i = 0; i < n; ++i) {
    Eigen::Vector2d px;
    if (proj.toPixel(freeEnd(lattice, spec.states[size_t(i)].X), &px)) {
      const std::string label = std::to_string(i + 1);
      const int w = render::textWidth(label, font);
      render::drawLabel(figure, int(px.x()) + font / 2, int(px.y()) - font - w / 2, label, font);
    }
  }
  return figure;
}

}  // namespace

render::Image drawFigure(render::SceneRenderer& renderer, const Scenario& sc,
                         const Lattice& lattice, const FigureSpec& spec) {
  std::vector<render::SceneObstacle> obstacles = sceneObstacles(sc);
  obstacles.insert(obstacles.end(), spec.marks.begin(), spec.marks.end());
  renderer.setObstacles(obstacles);
  renderer.setBody(bodyGrid(lattice));
  std::vector<Positions> all;
  for (const FigureState& s : spec.states)
    all.push_back(s.X);
  const int font = labelFont(spec.height);
  render::View view = sceneView(sc, obstacles, all, spec.width, spec.height);
  view.strain_range = spec.strain_range;
  render::Image figure =
      spec.style == RenderOptions::SnapshotStyle::kPanels && spec.states.size() > 1
          ? drawPanels(renderer, sc, lattice, spec, view, font)
          : drawOverlay(renderer, lattice, spec, view, font);
  if (figure.empty())
    return {};
  if (spec.strain_range > 0.0) {
    render::drawStrainLegend(figure, spec.strain_range, figure.width - font, font,
                             std::max(60, spec.height / 4), font, strainTitle(lattice));
  }
  if (!spec.caption.empty())
    render::drawCaption(figure, spec.caption, true, font);
  return figure;
}

namespace {

/// The frame files (frame_NNNN.png, and a .tmp a signal left) in dir.
void removeFrames(const fs::path& dir) {
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir, ec)) {
    const std::string name = e.path().filename().string();
    if (name.rfind("frame_", 0) == 0 &&
        (e.path().extension() == ".png" || e.path().extension() == ".tmp"))
      fs::remove(e.path(), ec);
  }
}

}  // namespace

namespace {

int encoderThreads(int asked) {
  if (asked >= 0)
    return asked;
  return std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
}

/// One frame, X, drawn into `image` (a reused buffer), with the legend when strain is coloured.
Status drawFrame(render::SceneRenderer& renderer, const render::View& view,
                 std::vector<render::LatticeDrawing>& drawing, const Positions& X,
                 const FramesSpec& spec, const Lattice& lattice, render::Image& image) {
  setDrawnShape(lattice, X, view.strain_range, drawing[0]);
  renderer.render(view, drawing, image);
  if (image.empty())
    return Error{renderer.lastError()};
  if (spec.strain_range > 0.0) {
    const int font = labelFont(spec.height);
    render::drawStrainLegend(image, spec.strain_range, image.width - font, font,
                             std::max(60, spec.height / 4), font, strainTitle(lattice));
  }
  return Ok{};
}

/// Draws every frame and queues it on the writer, which encodes and writes behind the drawing.
/// On an error or `stop` what the writer holds is dropped; the caller removes what it wrote.
Status drawAndQueueFrames(render::SceneRenderer& renderer, const Scenario& sc,
                          const Lattice& lattice, const std::vector<Positions>& frames,
                          const FramesSpec& spec, const fs::path& dir) {
  const std::vector<render::SceneObstacle> obstacles = sceneObstacles(sc);
  renderer.setObstacles(obstacles);
  renderer.setBody(bodyGrid(lattice));
  render::View view = sceneView(sc, obstacles, frames, spec.width, spec.height);
  view.strain_range = spec.strain_range;
  render::OrderedPngWriter writer(encoderThreads(spec.encoder_threads), spec.png);
  std::vector<render::LatticeDrawing> drawing(1);
  for (size_t f = 0; f < frames.size(); ++f) {
    if (spec.stop && spec.stop->load())
      return Error{kFramesInterrupted};
    render::Image image = writer.spare();
    if (Status ok = drawFrame(renderer, view, drawing, frames[f], spec, lattice, image); !ok)
      return ok;
    char name[32];
    std::snprintf(name, sizeof name, "frame_%04zu.png", f);
    if (Status ok = writer.push((dir / name).string(), std::move(image)); !ok)
      return ok;
    if (spec.progress)
      spec.progress(int(f + 1), int(frames.size()));
  }
  if (Status ok = writer.finish(); !ok)
    return ok;
  if (spec.stop && spec.stop->load())
    return Error{kFramesInterrupted};
  return Ok{};
}

/// The first line of a program's message, "" when it said nothing.
std::string firstLine(const std::string& text) {
  return text.substr(0, text.find('\n'));
}

/// animation.mp4 from the frames through ffmpeg, written to a temporary name and renamed, so a
/// failed or interrupted ffmpeg leaves no partial file. Sets summary.video or video_note.
void encodeVideo(const fs::path& dir, const fs::path& out, int frames, FramesSummary& summary) {
  const std::string ffmpeg = findOnPath("ffmpeg");
  if (ffmpeg.empty()) {
    summary.video_note = "ffmpeg is not installed (not on PATH): no MP4; the frames are PNGs";
    return;
  }
  if (frames < 2) {
    summary.video_note = "one frame only: no MP4";
    return;
  }
  const fs::path mp4 = out / "animation.mp4";
  const fs::path tmp = out / "animation.tmp.mp4";
  // yuv420p, which every player opens, needs even sides: an odd one loses its last pixel.
  const Result<ProgramOutput> ran =
      runProgram({ffmpeg, "-y", "-nostdin", "-loglevel", "error", "-framerate",
                  std::to_string(kFramesPerSecond), "-i", (dir / "frame_%04d.png").string(), "-vf",
                  "scale=trunc(iw/2)*2:trunc(ih/2)*2", "-c:v", "libx264", "-pix_fmt", "yuv420p",
                  "-crf", "18", tmp.string()});
  const int status = ran ? ran.value().exit_code : -1;
  std::error_code ec;
  if (status == 0 && fs::exists(tmp, ec)) {
    fs::rename(tmp, mp4, ec);
    if (!ec)
      summary.video = mp4.string();
  }
  if (summary.video.empty()) {
    fs::remove(tmp, ec);
    const std::string why = !ran ? ran.error().message : firstLine(ran.value().err);
    summary.video_note = "ffmpeg failed (exit status " + std::to_string(status) +
                         (why.empty() ? "" : ": " + why) + "): no MP4; the frames are PNGs";
  }
}

}  // namespace

Result<FramesSummary> writeFrames(render::SceneRenderer& renderer, const Scenario& sc,
                                  const Lattice& lattice, const std::vector<Positions>& frames,
                                  const FramesSpec& spec, const std::string& out) {
  const Stopwatch watch;
  FramesSummary summary;
  const fs::path dir = fs::path(out) / "frames";
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec)
    return Error{"cannot create " + dir.string() + ": " + ec.message()};
  removeFrames(dir);
  // An earlier run's MP4 would not show these frames, whether or not this run makes one.
  fs::remove(fs::path(out) / "animation.mp4", ec);
  if (Status ok = drawAndQueueFrames(renderer, sc, lattice, frames, spec, dir); !ok) {
    removeFrames(dir);  // all the frames or none
    return ok.error();
  }
  summary.written = static_cast<int>(frames.size());
  if (spec.video)
    encodeVideo(dir, out, summary.written, summary);
  summary.seconds = watch.seconds();
  return summary;
}

}  // namespace defvol
