// GlContext on OSMesa. The only file that includes osmesa.h (which pulls in the legacy GL/gl.h;
// the rest of render/ uses glcorearb.h). Link -lOSMesa alone: with libGL as well, GL calls go to
// the wrong dispatch table and stop working.
#include <GL/osmesa.h>

#include <cstring>
#include <vector>

#include "render/gl_context.h"

namespace defvol::render {

namespace {

constexpr int kSurfaceSize = 16;

class OsMesaContext final : public GlContext {
 public:
  OsMesaContext(OSMesaContext ctx) : ctx_(ctx), buffer_(4 * kSurfaceSize * kSurfaceSize) {}
  ~OsMesaContext() override {
    if (OSMesaGetCurrentContext() == ctx_)
      OSMesaMakeCurrent(nullptr, nullptr, GL_UNSIGNED_BYTE, 0, 0);
    OSMesaDestroyContext(ctx_);
  }

  Status makeCurrent() override {
    if (!OSMesaMakeCurrent(ctx_, buffer_.data(), GL_UNSIGNED_BYTE, kSurfaceSize, kSurfaceSize))
      return Error{"OSMesaMakeCurrent failed"};
    return Ok{};
  }
  int width() const override { return kSurfaceSize; }
  int height() const override { return kSurfaceSize; }
  GlProc procAddress(const char* name) const override {
    return reinterpret_cast<GlProc>(OSMesaGetProcAddress(name));
  }
  std::string description() const override {
    using GetString = const GLubyte* (*)(GLenum);
    const auto get = reinterpret_cast<GetString>(OSMesaGetProcAddress("glGetString"));
    if (!get)
      return "OSMesa";
    const auto str = [&](GLenum e) {
      const GLubyte* s = get(e);
      return s ? std::string(reinterpret_cast<const char*>(s)) : std::string("?");
    };
    return "OSMesa: " + str(GL_RENDERER) + ", OpenGL " + str(GL_VERSION);
  }

 private:
  OSMesaContext ctx_;
  std::vector<unsigned char> buffer_;
};

}  // namespace

Result<std::unique_ptr<GlContext>> createHeadlessContext() {
  const int attribs[] = {OSMESA_FORMAT,
                         OSMESA_RGBA,
                         OSMESA_DEPTH_BITS,
                         24,
                         OSMESA_STENCIL_BITS,
                         0,
                         OSMESA_ACCUM_BITS,
                         0,
                         OSMESA_PROFILE,
                         OSMESA_CORE_PROFILE,
                         OSMESA_CONTEXT_MAJOR_VERSION,
                         3,
                         OSMESA_CONTEXT_MINOR_VERSION,
                         3,
                         0};
  OSMesaContext ctx = OSMesaCreateContextAttribs(attribs, nullptr);
  if (!ctx) {
    return Error{
        "cannot create an OpenGL 3.3 core context with OSMesa (is libosmesa6 from Mesa installed? "
        "tools/install-deps.sh installs it; a GALLIUM_DRIVER other than llvmpipe may lack the "
        "core profile)"};
  }
  auto context = std::make_unique<OsMesaContext>(ctx);
  if (auto ok = context->makeCurrent(); !ok)
    return ok.error();
  return std::unique_ptr<GlContext>(std::move(context));
}

}  // namespace defvol::render
