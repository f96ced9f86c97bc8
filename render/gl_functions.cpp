#include "render/gl_functions.h"

namespace defvol::render {

Result<GlFunctions> loadGlFunctions(const GlContext& context) {
  GlFunctions gl;
#define DEFVOL_GL_LOAD(type, name)                                   \
  gl.name = reinterpret_cast<type>(context.procAddress("gl" #name)); \
  if (!gl.name)                                                      \
    return Error{"the OpenGL context has no gl" #name                \
                 " (OpenGL 3.3 core is needed; "                     \
                 "context: " +                                       \
                 context.description() + ")"};
  DEFVOL_GL_FUNCTIONS(DEFVOL_GL_LOAD)
#undef DEFVOL_GL_LOAD
  return gl;
}

}  // namespace defvol::render
