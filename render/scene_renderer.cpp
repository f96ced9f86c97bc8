#include "render/scene_renderer.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>
#include <tuple>

#include "render/colour_map.h"
#include "render/gl_functions.h"
#include "render/lattice_surface.h"
#include "sim/shape_checks.h"

namespace defvol::render {

namespace {

using Clock = std::chrono::steady_clock;

double since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

// ---- shaders ---------------------------------------------------------------------------------

const char* kSceneVertex = R"(#version 330 core
layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;
layout(location = 2) in vec3 a_colour;
layout(location = 3) in vec2 a_grid;
uniform mat4 u_view_projection;
uniform mat4 u_light_matrix;
uniform float u_normal_offset;
out vec3 v_position;
out vec3 v_normal;
out vec3 v_colour;
out vec2 v_grid;
out vec4 v_light;
void main() {
  v_position = a_position;
  v_normal = a_normal;
  v_colour = a_colour;
  v_grid = a_grid;
  v_light = u_light_matrix * vec4(a_position + u_normal_offset * a_normal, 1.0);
  gl_Position = u_view_projection * vec4(a_position, 1.0);
}
)";

// Modes: 0 obstacle, 1 lattice (lines along its springs), 2 ground (grid, fading out).
const char* kSceneFragment = R"(#version 330 core
in vec3 v_position;
in vec3 v_normal;
in vec3 v_colour;
in vec2 v_grid;
in vec4 v_light;
uniform int u_mode;
uniform vec3 u_eye;
uniform vec3 u_light_dir;
uniform float u_opacity;
uniform int u_lines;
uniform int u_shadows;
uniform sampler2DShadow u_shadow_map;
uniform float u_shadow_texel;
uniform float u_grid;
uniform vec3 u_ground_centre;
uniform float u_ground_fade0;
uniform float u_ground_fade1;
uniform float u_ground_band;
out vec4 o_colour;

vec3 toLinear(vec3 c) { return c * c; }  // gamma 2: close to sRGB, and cheap

float gridLine(vec2 p, float width) {
  vec2 d = abs(fract(p - 0.5) - 0.5) / max(fwidth(p), vec2(1e-5));
  return 1.0 - clamp(min(d.x, d.y) - width + 1.0, 0.0, 1.0);
}

float lit() {
  if (u_shadows == 0) return 1.0;
  vec3 p = v_light.xyz / v_light.w * 0.5 + 0.5;
  if (p.x <= 0.0 || p.x >= 1.0 || p.y <= 0.0 || p.y >= 1.0 || p.z >= 1.0) return 1.0;
  // One bilinear comparison: a 2x2 percentage-closer filter (softer edges cost 4x the lookups,
  // and the lookups are most of llvmpipe's time for this shader).
  return textureLod(u_shadow_map, p, 0.0);
}

void main() {
  vec3 n = normalize(v_normal);
  if (!gl_FrontFacing) n = -n;
  vec3 v = normalize(u_eye - v_position);
  vec3 base = toLinear(v_colour);
  float alpha = u_opacity;
  float shininess = 40.0, specular = 0.18;
  if (u_mode == 1 && u_lines != 0) {
    base *= 1.0 - 0.45 * gridLine(v_grid, 0.6);
    specular = 0.3;
  }
  if (u_mode == 0 && n.z > 0.95 && abs(v_position.z - u_ground_centre.z) < u_ground_band) {
    vec2 g = v_position.xy / u_grid;
    base *= 1.0 - 0.18 * gridLine(g, 0.5) - 0.12 * gridLine(g / 5.0, 0.8);
  }
  if (u_mode == 2) {
    vec2 g = v_position.xy / u_grid;
    base *= 1.0 - 0.22 * gridLine(g, 0.5) - 0.18 * gridLine(g / 5.0, 0.8);
    float r = length(v_position.xy - u_ground_centre.xy);
    alpha *= 1.0 - smoothstep(u_ground_fade0, u_ground_fade1, r);
    specular = 0.0;
  }
  float ndl = max(dot(n, u_light_dir), 0.0);
  float shadow = ndl > 0.0 ? lit() : 1.0;
  vec3 sky = vec3(0.60, 0.66, 0.76), bounce = vec3(0.34, 0.32, 0.30);
  vec3 ambient = mix(bounce, sky, 0.5 + 0.5 * n.z);
  float spec = 0.0;
  if (specular > 0.0 && ndl > 0.0) {
    vec3 h = normalize(u_light_dir + v);
    spec = specular * pow(max(dot(n, h), 0.0), shininess) * ndl;
  }
  vec3 key = vec3(1.0, 0.97, 0.92) * 1.1;
  vec3 c = base * (0.55 * ambient + key * ndl * mix(0.25, 1.0, shadow)) + spec * shadow;
  // A soft shoulder instead of clipping: lit faces keep their colour and lines.
  vec3 over = max(c - 0.75, 0.0);
  c = min(c, 0.75) + 0.25 * (1.0 - exp(-over / 0.25));
  o_colour = vec4(sqrt(c), alpha);
}
)";

const char* kDepthVertex = R"(#version 330 core
layout(location = 0) in vec3 a_position;
uniform mat4 u_light_matrix;
void main() { gl_Position = u_light_matrix * vec4(a_position, 1.0); }
)";

const char* kDepthFragment = R"(#version 330 core
void main() {}
)";

const char* kBackgroundVertex = R"(#version 330 core
out float v_height;
void main() {
  vec2 p = vec2((gl_VertexID & 1) * 4.0 - 1.0, (gl_VertexID & 2) * 2.0 - 1.0);
  v_height = p.y * 0.5 + 0.5;
  gl_Position = vec4(p, 0.0, 1.0);
}
)";

const char* kBackgroundFragment = R"(#version 330 core
in float v_height;
out vec4 o_colour;
void main() {
  vec3 top = vec3(0.83, 0.87, 0.93), bottom = vec3(0.98, 0.98, 0.99);
  o_colour = vec4(mix(bottom, top, clamp(v_height, 0.0, 1.0)), 1.0);
}
)";

// ---- GPU objects -----------------------------------------------------------------------------

constexpr int kFloats = 11;  // position 3, normal 3, colour 3, grid 2

struct GpuMesh {
  unsigned vao = 0, vbo = 0, ebo = 0;
  int indices = 0;
};

}  // namespace

struct SceneRenderer::Impl {
  std::unique_ptr<GlContext> context;
  GlFunctions gl;
  RendererSettings settings;
  int samples = 1;
  unsigned scene_program = 0, depth_program = 0, background_program = 0;
  unsigned empty_vao = 0;
  // Framebuffers, remade when the size changes.
  int fb_width = 0, fb_height = 0;
  unsigned msaa_fbo = 0, msaa_colour = 0, msaa_depth = 0;
  unsigned resolve_fbo = 0, resolve_colour = 0;
  unsigned shadow_fbo = 0, shadow_texture = 0;
  // Geometry
  struct Obstacle {
    GpuMesh mesh;
    float opacity = 1.0f;
    bool casts_shadow = true;
    Eigen::AlignedBox3d box;
  };
  std::vector<Obstacle> obstacles;
  GpuMesh ground;
  const Lattice* lattice = nullptr;
  LatticeSurface surface;
  std::vector<GpuMesh> lattice_meshes;  // one per state slot
  std::vector<float> scratch;
  std::vector<std::uint8_t> pixels;

  ~Impl() {
    if (!context || !context->makeCurrent())
      return;
    auto drop = [&](GpuMesh& m) {
      gl.DeleteBuffers(1, &m.vbo);
      gl.DeleteBuffers(1, &m.ebo);
      gl.DeleteVertexArrays(1, &m.vao);
    };
    for (auto& o : obstacles)
      drop(o.mesh);
    for (auto& m : lattice_meshes)
      drop(m);
    drop(ground);
    releaseFramebuffers();
    gl.DeleteFramebuffers(1, &shadow_fbo);
    gl.DeleteTextures(1, &shadow_texture);
    gl.DeleteVertexArrays(1, &empty_vao);
    gl.DeleteProgram(scene_program);
    gl.DeleteProgram(depth_program);
    gl.DeleteProgram(background_program);
  }

  Result<unsigned> compile(const char* vertex, const char* fragment, const char* name) {
    unsigned shaders[2];
    const char* sources[2] = {vertex, fragment};
    const GLenum kinds[2] = {GL_VERTEX_SHADER, GL_FRAGMENT_SHADER};
    for (int i = 0; i < 2; ++i) {
      shaders[i] = gl.CreateShader(kinds[i]);
      gl.ShaderSource(shaders[i], 1, &sources[i], nullptr);
      gl.CompileShader(shaders[i]);
      int ok = 0;
      gl.GetShaderiv(shaders[i], GL_COMPILE_STATUS, &ok);
      if (!ok) {
        char log[2048] = "";
        gl.GetShaderInfoLog(shaders[i], sizeof log, nullptr, log);
        return Error{std::string("internal error: the ") + name +
                     " shader does not compile: " + log};
      }
    }
    const unsigned program = gl.CreateProgram();
    gl.AttachShader(program, shaders[0]);
    gl.AttachShader(program, shaders[1]);
    gl.LinkProgram(program);
    gl.DeleteShader(shaders[0]);
    gl.DeleteShader(shaders[1]);
    int ok = 0;
    gl.GetProgramiv(program, GL_LINK_STATUS, &ok);
    if (!ok) {
      char log[2048] = "";
      gl.GetProgramInfoLog(program, sizeof log, nullptr, log);
      return Error{std::string("internal error: the ") + name + " shader does not link: " + log};
    }
    return program;
  }

  void releaseFramebuffers() {
    gl.DeleteFramebuffers(1, &msaa_fbo);
    gl.DeleteRenderbuffers(1, &msaa_colour);
    gl.DeleteRenderbuffers(1, &msaa_depth);
    gl.DeleteFramebuffers(1, &resolve_fbo);
    gl.DeleteRenderbuffers(1, &resolve_colour);
    msaa_fbo = msaa_colour = msaa_depth = resolve_fbo = resolve_colour = 0;
  }

  /// False when the driver cannot make them (too large for its memory).
  bool ensureFramebuffers(int w, int h) {
    if (w == fb_width && h == fb_height && msaa_fbo)
      return true;
    releaseFramebuffers();
    fb_width = w;
    fb_height = h;
    gl.GenRenderbuffers(1, &msaa_colour);
    gl.BindRenderbuffer(GL_RENDERBUFFER, msaa_colour);
    gl.RenderbufferStorageMultisample(GL_RENDERBUFFER, samples, GL_RGBA8, w, h);
    gl.GenRenderbuffers(1, &msaa_depth);
    gl.BindRenderbuffer(GL_RENDERBUFFER, msaa_depth);
    gl.RenderbufferStorageMultisample(GL_RENDERBUFFER, samples, GL_DEPTH_COMPONENT24, w, h);
    gl.GenFramebuffers(1, &msaa_fbo);
    gl.BindFramebuffer(GL_FRAMEBUFFER, msaa_fbo);
    gl.FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, msaa_colour);
    gl.FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, msaa_depth);
    gl.GenRenderbuffers(1, &resolve_colour);
    gl.BindRenderbuffer(GL_RENDERBUFFER, resolve_colour);
    gl.RenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, w, h);
    gl.GenFramebuffers(1, &resolve_fbo);
    gl.BindFramebuffer(GL_FRAMEBUFFER, resolve_fbo);
    gl.FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER,
                               resolve_colour);
    const GLenum status = gl.CheckFramebufferStatus(GL_FRAMEBUFFER);
    gl.BindFramebuffer(GL_FRAMEBUFFER, msaa_fbo);
    const GLenum msaa_status = gl.CheckFramebufferStatus(GL_FRAMEBUFFER);
    const GLenum error = gl.GetError();
    if (status != GL_FRAMEBUFFER_COMPLETE || msaa_status != GL_FRAMEBUFFER_COMPLETE ||
        error != GL_NO_ERROR) {
      releaseFramebuffers();
      fb_width = fb_height = 0;
      return false;
    }
    return true;
  }

  void ensureShadowMap() {
    if (shadow_texture)
      return;
    const int n = settings.shadow_size;
    gl.GenTextures(1, &shadow_texture);
    gl.BindTexture(GL_TEXTURE_2D, shadow_texture);
    gl.TexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT24, n, n, 0, GL_DEPTH_COMPONENT, GL_FLOAT,
                  nullptr);
    gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_BORDER);
    gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_BORDER);
    const float border[4] = {1.0f, 1.0f, 1.0f, 1.0f};
    gl.TexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, border);
    gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_MODE, GL_COMPARE_REF_TO_TEXTURE);
    gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_FUNC, GL_LEQUAL);
    gl.GenFramebuffers(1, &shadow_fbo);
    gl.BindFramebuffer(GL_FRAMEBUFFER, shadow_fbo);
    gl.FramebufferTexture2D(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_TEXTURE_2D, shadow_texture, 0);
    gl.DrawBuffer(GL_NONE);
    gl.ReadBuffer(GL_NONE);
  }

  GpuMesh makeMesh() {
    GpuMesh m;
    gl.GenVertexArrays(1, &m.vao);
    gl.GenBuffers(1, &m.vbo);
    gl.GenBuffers(1, &m.ebo);
    gl.BindVertexArray(m.vao);
    gl.BindBuffer(GL_ARRAY_BUFFER, m.vbo);
    gl.BindBuffer(GL_ELEMENT_ARRAY_BUFFER, m.ebo);
    const int stride = kFloats * sizeof(float);
    const int sizes[4] = {3, 3, 3, 2};
    int offset = 0;
    for (unsigned a = 0; a < 4; ++a) {
      gl.EnableVertexAttribArray(a);
      gl.VertexAttribPointer(a, sizes[a], GL_FLOAT, GL_FALSE, stride,
                             reinterpret_cast<const void*>(static_cast<std::uintptr_t>(offset)));
      offset += sizes[a] * static_cast<int>(sizeof(float));
    }
    gl.BindVertexArray(0);
    return m;
  }

  /// Interleaves and uploads; colours per vertex (#V by 3) or one for all.
  void upload(GpuMesh& m, const Eigen::MatrixX3f& V, const Eigen::MatrixX3f& N,
              const Eigen::MatrixX3f* colours, const Eigen::Vector3f& colour,
              const Eigen::MatrixX2f* grid, const Eigen::MatrixX3i* F) {
    const Eigen::Index n = V.rows();
    scratch.resize(static_cast<size_t>(n) * kFloats);
    for (Eigen::Index i = 0; i < n; ++i) {
      float* p = scratch.data() + i * kFloats;
      for (int k = 0; k < 3; ++k) {
        p[k] = V(i, k);
        p[3 + k] = N(i, k);
        p[6 + k] = colours ? (*colours)(i, k) : colour[k];
      }
      p[9] = grid ? (*grid)(i, 0) : 0.0f;
      p[10] = grid ? (*grid)(i, 1) : 0.0f;
    }
    gl.BindBuffer(GL_ARRAY_BUFFER, m.vbo);
    gl.BufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(scratch.size() * sizeof(float)),
                  scratch.data(), GL_DYNAMIC_DRAW);
    if (F) {
      std::vector<unsigned> idx(static_cast<size_t>(F->size()));
      for (Eigen::Index f = 0; f < F->rows(); ++f) {
        for (int k = 0; k < 3; ++k)
          idx[static_cast<size_t>(3 * f + k)] = static_cast<unsigned>((*F)(f, k));
      }
      gl.BindVertexArray(m.vao);
      gl.BindBuffer(GL_ELEMENT_ARRAY_BUFFER, m.ebo);
      gl.BufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(idx.size() * sizeof(unsigned)),
                    idx.data(), GL_STATIC_DRAW);
      gl.BindVertexArray(0);
      m.indices = static_cast<int>(idx.size());
    }
  }

  void draw(const GpuMesh& m) {
    gl.BindVertexArray(m.vao);
    gl.DrawElements(GL_TRIANGLES, m.indices, GL_UNSIGNED_INT, nullptr);
  }

  int uniform(unsigned program, const char* name) { return gl.GetUniformLocation(program, name); }
  void setMatrix(unsigned program, const char* name, const Eigen::Matrix4d& m) {
    const Eigen::Matrix4f f = m.cast<float>();  // column-major, as GL wants
    gl.UniformMatrix4fv(uniform(program, name), 1, GL_FALSE, f.data());
  }
  void setVec3(unsigned program, const char* name, const Eigen::Vector3d& v) {
    const Eigen::Vector3f f = v.cast<float>();
    gl.Uniform3fv(uniform(program, name), 1, f.data());
  }
};

SceneRenderer::SceneRenderer(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
SceneRenderer::~SceneRenderer() = default;

Result<std::unique_ptr<SceneRenderer>> SceneRenderer::create(const RendererSettings& settings,
                                                             std::unique_ptr<GlContext> context) {
  if (!context) {
    auto made = createHeadlessContext();
    if (!made)
      return made.error();
    context = std::move(made).value();
  }
  if (auto ok = context->makeCurrent(); !ok)
    return ok.error();
  auto impl = std::make_unique<Impl>();
  auto gl = loadGlFunctions(*context);
  if (!gl)
    return gl.error();
  impl->gl = gl.value();
  impl->context = std::move(context);
  impl->settings = settings;
  impl->settings.shadow_size = std::clamp(settings.shadow_size, 256, 8192);
  int max_samples = 1;
  impl->gl.GetIntegerv(GL_MAX_SAMPLES, &max_samples);
  impl->samples = std::clamp(settings.samples, 1, std::max(1, max_samples));
  for (auto [program, v, f, name] :
       {std::tuple{&impl->scene_program, kSceneVertex, kSceneFragment, "scene"},
        std::tuple{&impl->depth_program, kDepthVertex, kDepthFragment, "shadow"},
        std::tuple{&impl->background_program, kBackgroundVertex, kBackgroundFragment,
                   "background"}}) {
    auto p = impl->compile(v, f, name);
    if (!p)
      return p.error();
    *program = p.value();
  }
  impl->gl.GenVertexArrays(1, &impl->empty_vao);
  impl->ground = impl->makeMesh();
  if (const GLenum e = impl->gl.GetError(); e != GL_NO_ERROR)
    return Error{"OpenGL error " + std::to_string(e) + " while setting up the renderer"};
  return std::unique_ptr<SceneRenderer>(new SceneRenderer(std::move(impl)));
}

std::string SceneRenderer::description() const {
  return impl_->context->description() + ", " + std::to_string(impl_->samples) + "x MSAA";
}

int SceneRenderer::samples() const {
  return impl_->samples;
}

void SceneRenderer::setObstacles(const std::vector<SceneObstacle>& obstacles) {
  Impl& r = *impl_;
  (void)r.context->makeCurrent();
  for (auto& o : r.obstacles) {
    r.gl.DeleteBuffers(1, &o.mesh.vbo);
    r.gl.DeleteBuffers(1, &o.mesh.ebo);
    r.gl.DeleteVertexArrays(1, &o.mesh.vao);
  }
  r.obstacles.clear();
  for (const SceneObstacle& o : obstacles) {
    Impl::Obstacle g;
    g.mesh = r.makeMesh();
    r.upload(g.mesh, o.mesh.V, o.mesh.N, nullptr, o.colour, nullptr, &o.mesh.F);
    g.opacity = std::clamp(o.opacity, 0.0f, 1.0f);
    g.casts_shadow = o.casts_shadow;
    for (Eigen::Index i = 0; i < o.mesh.V.rows(); ++i)
      g.box.extend(o.mesh.V.row(i).transpose().cast<double>());
    r.obstacles.push_back(g);
  }
}

void SceneRenderer::setLattice(const Lattice& lattice) {
  impl_->lattice = &lattice;
  impl_->surface = latticeSurface(lattice);
  for (GpuMesh& m : impl_->lattice_meshes)
    m.indices = 0;  // another topology: every slot uploads its triangles again
}

double niceGridSpacing(const Eigen::AlignedBox3d& bounds) {
  const Eigen::Vector3d d = bounds.sizes();
  const double target = std::max({d.x(), d.y(), 1e-3}) / 15.0;
  const double p = std::pow(10.0, std::floor(std::log10(target)));
  for (double m : {1.0, 2.0, 5.0}) {
    if (m * p >= target * 0.7)
      return m * p;
  }
  return 10.0 * p;
}

void SceneRenderer::render(const View& view, const std::vector<LatticeDrawing>& states,
                           Image& out) {
  Impl& r = *impl_;
  GlFunctions& gl = r.gl;
  const auto t0 = Clock::now();
  (void)r.context->makeCurrent();
  const int w = std::max(1, view.width), h = std::max(1, view.height);
  if (!r.ensureFramebuffers(w, h)) {
    out = Image();
    error_ = "cannot make a " + std::to_string(w) + "x" + std::to_string(h) + " framebuffer with " +
             std::to_string(r.samples) +
             " samples (out of memory?); use a smaller --width/--height or fewer --samples";
    return;
  }
  error_.clear();

  // Lattice states: geometry and colours.
  const bool strain = view.strain_range > 0.0 && r.lattice;
  while (r.lattice_meshes.size() < states.size())
    r.lattice_meshes.push_back(r.makeMesh());
  std::vector<Eigen::AlignedBox3d> state_boxes(states.size());
  if (r.lattice) {
    Eigen::MatrixX3f V, N, C;
    for (size_t s = 0; s < states.size(); ++s) {
      surfaceGeometry(r.surface, states[s].X, V, N);
      if (strain) {
        const Eigen::VectorXd e = massStrain(*r.lattice, states[s].X);
        C.resize(V.rows(), 3);
        for (Eigen::Index i = 0; i < V.rows(); ++i)
          C.row(i) = strainColour(e[r.surface.mass[static_cast<size_t>(i)]], view.strain_range)
                         .transpose();
      }
      const bool first_upload = r.lattice_meshes[s].indices == 0;
      r.upload(r.lattice_meshes[s], V, N, strain ? &C : nullptr, states[s].colour, &r.surface.grid,
               first_upload ? &r.surface.F : nullptr);
      for (Eigen::Index i = 0; i < V.rows(); ++i)
        state_boxes[s].extend(V.row(i).transpose().cast<double>());
    }
  }

  // Camera, light, ground.
  double near = 0.0, far = 0.0;
  Eigen::AlignedBox3d all = view.bounds;
  const double radius = 0.5 * all.sizes().norm();
  const double ground_z = view.ground_height ? *view.ground_height : all.min().z() - 1e-3 * radius;
  const Eigen::Vector3d centre = all.center();
  Eigen::AlignedBox3d depth_box = all;
  depth_box.extend(Eigen::Vector3d(centre.x() - 4 * radius, centre.y() - 4 * radius, ground_z));
  depth_box.extend(Eigen::Vector3d(centre.x() + 4 * radius, centre.y() + 4 * radius, ground_z));
  depthRange(view.camera, depth_box, &near, &far);
  const Eigen::Matrix4d view_projection =
      projectionMatrix(view.camera.fov, double(w) / double(h), near, far) * viewMatrix(view.camera);
  // Key light above, behind and to the left of the camera: shadows fall back and to the right.
  Eigen::Vector3d back = view.camera.eye - view.camera.target;
  back.z() = 0.0;
  back = back.norm() > 1e-9 ? back.normalized() : Eigen::Vector3d::UnitY();
  const Eigen::Vector3d right = Eigen::Vector3d::UnitZ().cross(back).normalized();
  const Eigen::Vector3d light =
      (0.45 * back - 0.55 * right + 1.3 * Eigen::Vector3d::UnitZ()).normalized();
  CameraView light_cam;
  light_cam.target = centre;
  light_cam.eye = centre + 2.0 * radius * light;
  light_cam.up = std::abs(light.z()) > 0.99 ? Eigen::Vector3d::UnitY() : Eigen::Vector3d::UnitZ();
  Eigen::Matrix4d ortho = Eigen::Matrix4d::Identity();
  ortho(0, 0) = ortho(1, 1) = 1.0 / radius;
  ortho(2, 2) = -1.0 / radius;  // depth over [radius, 3 radius] along the light
  ortho(2, 3) = -2.0;
  const Eigen::Matrix4d light_matrix = ortho * viewMatrix(light_cam);
  const double grid = view.grid_spacing > 0.0 ? view.grid_spacing : niceGridSpacing(all);

  {
    Eigen::MatrixX3f V(4, 3), N(4, 3);
    const float R = static_cast<float>(4.0 * radius);
    const float cx = static_cast<float>(centre.x()), cy = static_cast<float>(centre.y());
    const float z = static_cast<float>(ground_z);
    V << cx - R, cy - R, z, cx + R, cy - R, z, cx + R, cy + R, z, cx - R, cy + R, z;
    N.rowwise() = Eigen::RowVector3f(0, 0, 1);
    Eigen::MatrixX3i F(2, 3);
    F << 0, 1, 2, 0, 2, 3;
    r.upload(r.ground, V, N, nullptr, Eigen::Vector3f(0.97f, 0.97f, 0.96f), nullptr,
             r.ground.indices ? nullptr : &F);
  }

  // Shadow pass: opaque things only.
  const bool shadows = r.settings.shadows;
  if (shadows) {
    r.ensureShadowMap();
    gl.BindFramebuffer(GL_FRAMEBUFFER, r.shadow_fbo);
    gl.Viewport(0, 0, r.settings.shadow_size, r.settings.shadow_size);
    gl.Enable(GL_DEPTH_TEST);
    gl.DepthMask(GL_TRUE);
    gl.Clear(GL_DEPTH_BUFFER_BIT);
    gl.Disable(GL_CULL_FACE);
    gl.Enable(GL_POLYGON_OFFSET_FILL);
    gl.PolygonOffset(2.0f, 4.0f);
    gl.UseProgram(r.depth_program);
    r.setMatrix(r.depth_program, "u_light_matrix", light_matrix);
    for (const auto& o : r.obstacles) {
      if (o.opacity >= 0.999f && o.casts_shadow)
        r.draw(o.mesh);
    }
    for (size_t s = 0; s < states.size(); ++s) {
      if (states[s].opacity >= 0.999f && r.lattice)
        r.draw(r.lattice_meshes[s]);
    }
    gl.Disable(GL_POLYGON_OFFSET_FILL);
  }

  gl.BindFramebuffer(GL_FRAMEBUFFER, r.msaa_fbo);
  gl.Viewport(0, 0, w, h);
  gl.Enable(GL_MULTISAMPLE);
  gl.Disable(GL_DEPTH_TEST);
  gl.DepthMask(GL_TRUE);
  gl.Disable(GL_BLEND);
  gl.Clear(GL_DEPTH_BUFFER_BIT);
  gl.UseProgram(r.background_program);
  gl.BindVertexArray(r.empty_vao);
  gl.DrawArrays(GL_TRIANGLES, 0, 3);

  // The background wrote alpha 1; nothing after it changes alpha, so the image stays opaque.
  gl.ColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_FALSE);
  gl.Enable(GL_DEPTH_TEST);
  gl.DepthFunc(GL_LEQUAL);
  const unsigned p = r.scene_program;
  gl.UseProgram(p);
  r.setMatrix(p, "u_view_projection", view_projection);
  r.setMatrix(p, "u_light_matrix", light_matrix);
  r.setVec3(p, "u_eye", view.camera.eye);
  r.setVec3(p, "u_light_dir", light);
  r.setVec3(p, "u_ground_centre", Eigen::Vector3d(centre.x(), centre.y(), ground_z));
  gl.Uniform1f(r.uniform(p, "u_ground_fade0"), static_cast<float>(1.2 * radius));
  gl.Uniform1f(r.uniform(p, "u_ground_fade1"), static_cast<float>(3.5 * radius));
  gl.Uniform1f(r.uniform(p, "u_ground_band"), static_cast<float>(1e-3 * radius));
  gl.Uniform1f(r.uniform(p, "u_grid"), static_cast<float>(grid));
  gl.Uniform1i(r.uniform(p, "u_lines"), view.lattice_lines ? 1 : 0);
  gl.Uniform1i(r.uniform(p, "u_shadows"), shadows ? 1 : 0);
  gl.Uniform1f(r.uniform(p, "u_shadow_texel"), 1.0f / static_cast<float>(r.settings.shadow_size));
  // Shadow lookups start a texel and a half off the surface, along its normal: no acne.
  gl.Uniform1f(r.uniform(p, "u_normal_offset"),
               static_cast<float>(3.0 * radius / r.settings.shadow_size));
  gl.ActiveTexture(GL_TEXTURE0);
  gl.BindTexture(GL_TEXTURE_2D, shadows ? r.shadow_texture : 0);
  gl.Uniform1i(r.uniform(p, "u_shadow_map"), 0);
  const int mode = r.uniform(p, "u_mode"), opacity = r.uniform(p, "u_opacity");

  // Opaque obstacles and states (culled: every surface here is closed and outward-facing).
  gl.Enable(GL_CULL_FACE);
  gl.CullFace(GL_BACK);
  gl.Uniform1f(opacity, 1.0f);
  gl.Uniform1i(mode, 0);
  for (const auto& o : r.obstacles) {
    if (o.opacity >= 0.999f)
      r.draw(o.mesh);
  }
  gl.Uniform1i(mode, 1);
  for (size_t s = 0; s < states.size(); ++s) {
    if (states[s].opacity >= 0.999f && r.lattice)
      r.draw(r.lattice_meshes[s]);
  }

  // The ground, blended into the background as it fades; pushed back so that an obstacle's
  // bottom face lying on it wins.
  gl.Enable(GL_BLEND);
  gl.BlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
  if (view.ground) {
    gl.Disable(GL_CULL_FACE);
    gl.Enable(GL_POLYGON_OFFSET_FILL);
    gl.PolygonOffset(1.0f, 2.0f);
    gl.DepthMask(GL_FALSE);
    gl.Uniform1i(mode, 2);
    gl.Uniform1f(opacity, 1.0f);
    r.draw(r.ground);
    gl.DepthMask(GL_TRUE);
    gl.Disable(GL_POLYGON_OFFSET_FILL);
  }

  // See-through things, back to front.
  struct Item {
    double depth;
    int obstacle;  // −1: a lattice state
    size_t state;
  };
  std::vector<Item> items;
  const Eigen::Vector3d forward = (view.camera.target - view.camera.eye).normalized();
  for (size_t i = 0; i < r.obstacles.size(); ++i) {
    if (r.obstacles[i].opacity < 0.999f)
      items.push_back(
          {(r.obstacles[i].box.center() - view.camera.eye).dot(forward), static_cast<int>(i), 0});
  }
  for (size_t s = 0; s < states.size(); ++s) {
    if (states[s].opacity < 0.999f && r.lattice)
      items.push_back({(state_boxes[s].center() - view.camera.eye).dot(forward), -1, s});
  }
  std::stable_sort(items.begin(), items.end(),
                   [](const Item& a, const Item& b) { return a.depth > b.depth; });
  for (const Item& it : items) {
    if (it.obstacle >= 0) {
      // Every layer, both sides, without writing depth: holes and tunnels inside show through.
      gl.Disable(GL_CULL_FACE);
      gl.DepthMask(GL_FALSE);
      gl.Uniform1i(mode, 0);
      gl.Uniform1f(opacity, r.obstacles[static_cast<size_t>(it.obstacle)].opacity);
      r.draw(r.obstacles[static_cast<size_t>(it.obstacle)].mesh);
      gl.DepthMask(GL_TRUE);
    } else {
      // Nearest layer only: depth first, then colour where it is equal.
      gl.Enable(GL_CULL_FACE);
      gl.ColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
      r.draw(r.lattice_meshes[it.state]);
      gl.ColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_FALSE);
      gl.DepthMask(GL_FALSE);
      // Pulled a little towards the camera: llvmpipe's depth-only and colour passes need not
      // round the same depth alike, and the colour pass must pass where the depth pass wrote.
      gl.Enable(GL_POLYGON_OFFSET_FILL);
      gl.PolygonOffset(-1.0f, -2.0f);
      gl.Uniform1i(mode, 1);
      gl.Uniform1f(opacity, states[it.state].opacity);
      r.draw(r.lattice_meshes[it.state]);
      gl.Disable(GL_POLYGON_OFFSET_FILL);
      gl.DepthMask(GL_TRUE);
    }
  }
  gl.Disable(GL_BLEND);
  gl.ColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  gl.Finish();
  timings_.draw = since(t0);

  // Resolve the samples, read back, flip to top-down rows.
  const auto t1 = Clock::now();
  gl.BindFramebuffer(GL_READ_FRAMEBUFFER, r.msaa_fbo);
  gl.BindFramebuffer(GL_DRAW_FRAMEBUFFER, r.resolve_fbo);
  gl.BlitFramebuffer(0, 0, w, h, 0, 0, w, h, GL_COLOR_BUFFER_BIT, GL_NEAREST);
  gl.BindFramebuffer(GL_READ_FRAMEBUFFER, r.resolve_fbo);
  gl.PixelStorei(GL_PACK_ALIGNMENT, 1);
  r.pixels.resize(std::size_t(w) * h * 4);
  gl.ReadPixels(0, 0, w, h, GL_RGBA, GL_UNSIGNED_BYTE, r.pixels.data());
  out.width = w;
  out.height = h;
  out.rgba.resize(r.pixels.size());  // reused between frames: no fresh pages to fault in
  const std::size_t row = std::size_t(w) * 4;
  for (int y = 0; y < h; ++y)
    std::memcpy(out.rgba.data() + std::size_t(y) * row,
                r.pixels.data() + std::size_t(h - 1 - y) * row, row);
  timings_.readback = since(t1);
}

Image SceneRenderer::render(const View& view, const std::vector<LatticeDrawing>& states) {
  Image image;
  render(view, states, image);
  return image;
}

}  // namespace defvol::render
