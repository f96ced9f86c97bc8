#pragma once
// A headless OpenGL context behind a small interface, so that the renderer does not know which
// library made it. Today: OSMesa (Mesa's off-screen software rasterizer, llvmpipe). OSMesa is gone
// from Mesa 25.1; an EGL surfaceless backend joins by implementing GlContext and adding a case to
// createHeadlessContext. The renderer draws into its own framebuffer objects, so the context's
// default surface only has to exist.
#include <memory>
#include <string>

#include "core/result.h"

namespace defvol::render {

/// An OpenGL entry point as the loader hands it out; cast to the function's own type.
using GlProc = void (*)();

class GlContext {
 public:
  virtual ~GlContext() = default;
  GlContext() = default;
  GlContext(const GlContext&) = delete;
  GlContext& operator=(const GlContext&) = delete;

  /// Makes this context current on the calling thread.
  virtual Status makeCurrent() = 0;
  /// Size of the default surface [pixels] (the renderer uses framebuffer objects of any size).
  virtual int width() const = 0;
  virtual int height() const = 0;
  /// An OpenGL function by name ("glDrawArrays"), or nullptr.
  virtual GlProc procAddress(const char* name) const = 0;
  /// "OSMesa: Mesa 22.3.6, llvmpipe (LLVM 15.0.6, 256 bits), OpenGL 4.5 core".
  virtual std::string description() const = 0;
};

/// A current GL 3.3+ core-profile context with a small default surface. Errors say why (no
/// OSMesa, no core profile) and what to install.
Result<std::unique_ptr<GlContext>> createHeadlessContext();

}  // namespace defvol::render
