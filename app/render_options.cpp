#include "app/render_options.h"

#include <unistd.h>

#include <filesystem>

namespace defvol::app {

namespace fs = std::filesystem;

void addRenderFlags(CLI::App& cmd, RenderFlags& f, bool frames) {
  if (frames) {
    cmd.add_option("--frames", f.frames, "animation frames (default: the scenario's render.frames)")
        ->check(CLI::Range(1, 100000));
    cmd.add_flag("--no-frames", f.no_frames, "only the snapshot figure");
    cmd.add_flag("--no-video", f.no_video, "no MP4 even when ffmpeg is installed");
    cmd.add_option("--gltf", f.gltf,
                   "also write the path as one binary glTF 2.0 file (OUT.glb): the obstacles and "
                   "the lattice animated at 30 frames/s, the same frames as the PNGs");
  }
  cmd.add_option("--snapshots", f.snapshots, "states in the snapshot figure")
      ->check(CLI::Range(1, 64));
  cmd.add_option("--style", f.style, "snapshot figure: overlay or panels")
      ->check(CLI::IsMember({"overlay", "panels"}));
  cmd.add_option("--width", f.width, "image width [pixels]")->check(CLI::Range(16, 8192));
  cmd.add_option("--height", f.height, "image height [pixels]")->check(CLI::Range(16, 8192));
  cmd.add_flag("--strain-colours", f.strain_colours, "colour the lattice by local strain");
  cmd.add_option("--samples", f.samples, "MSAA samples per pixel (1: no anti-aliasing)")
      ->check(CLI::IsMember({1, 2, 4, 8}));
  cmd.add_flag("--no-shadows", f.no_shadows, "no shadows (a little faster)");
}

render::RendererSettings rendererSettings(const RenderFlags& f) {
  render::RendererSettings s;
  s.samples = f.samples;
  s.shadows = !f.no_shadows;
  return s;
}

Status checkGltfTarget(const std::string& path) {
  if (path.empty())
    return Ok{};
  if (fs::path(path).extension() != ".glb")
    return Error{"--gltf: " + path +
                 " must end in .glb (defvol writes binary glTF); e.g. --gltf out/path.glb"};
  std::error_code ec;
  if (fs::is_directory(path, ec))
    return Error{"--gltf: " + path + " is a directory, not a file; name a .glb file inside it"};
  return Ok{};
}

RenderOptions applyRenderFlags(RenderOptions o, const RenderFlags& f) {
  if (f.frames > 0)
    o.frames = f.frames;
  if (f.snapshots > 0)
    o.snapshots = f.snapshots;
  if (f.width > 0)
    o.width = f.width;
  if (f.height > 0)
    o.height = f.height;
  if (!f.style.empty())
    o.snapshot_style = f.style == "overlay" ? RenderOptions::SnapshotStyle::kOverlay
                                            : RenderOptions::SnapshotStyle::kPanels;
  if (f.strain_colours)
    o.strain_colours = true;
  return o;
}

std::string shippedScenarioDir() {
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    const fs::path installed = exe.parent_path().parent_path() / "share" / "defvol" / "scenarios";
    if (fs::is_directory(installed, ec))
      return installed.string();
  }
#ifdef DEFVOL_SOURCE_DIR
  const fs::path source = fs::path(DEFVOL_SOURCE_DIR) / "scenarios";
  if (fs::is_directory(source, ec))
    return source.string();
#endif
  return "";
}

}  // namespace defvol::app
