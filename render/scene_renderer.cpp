#include "render/scene_renderer.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <cstring>
#include <tuple>

#include "core/stopwatch.h"
#include "render/colour_map.h"
#include "render/gl_functions.h"
#include "render/lattice_surface.h"
#include "render/scene_shaders.h"

namespace defvol::render {

namespace {

// ---- GPU objects -----------------------------------------------------------------------------

constexpr int kFloats = 11;  // position 3, normal 3, colour 3, grid 2

struct GpuMesh {
  unsigned vao = 0, vbo = 0, ebo = 0;
  int indices = 0;
};

/// Where a frame looks from and how it is lit, from the view alone.
struct FrameSetup {
  Eigen::Matrix4d view_projection, light_matrix;
  Eigen::Vector3d light;   ///< unit direction towards the key light
  Eigen::Vector3d centre;  ///< of the view's bounds
  double radius = 1.0;     ///< half the bounds' diagonal
  double ground_z = 0.0;
  double grid = 1.0;  ///< ground grid spacing [m]
};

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

FrameSetup frameSetup(const View& view, int w, int h) {
  FrameSetup f;
  const Eigen::AlignedBox3d& all = view.bounds;
  f.radius = 0.5 * all.sizes().norm();
  const double radius = f.radius;
  f.ground_z = view.ground_height ? *view.ground_height : all.min().z() - 1e-3 * radius;
  f.centre = all.center();
  const Eigen::Vector3d& centre = f.centre;
  Eigen::AlignedBox3d depth_box = all;
  depth_box.extend(Eigen::Vector3d(centre.x() - 4 * radius, centre.y() - 4 * radius, f.ground_z));
  depth_box.extend(Eigen::Vector3d(centre.x() + 4 * radius, centre.y() + 4 * radius, f.ground_z));
  double near = 0.0, far = 0.0;
  depthRange(view.camera, depth_box, &near, &far);
  f.view_projection =
      projectionMatrix(view.camera.fov, double(w) / double(h), near, far) * viewMatrix(view.camera);
  // Key light above, behind and to the left of the camera: shadows fall back and to the right.
  Eigen::Vector3d back = view.camera.eye - view.camera.target;
  back.z() = 0.0;
  back = back.norm() > 1e-9 ? back.normalized() : Eigen::Vector3d::UnitY();
  const Eigen::Vector3d right = Eigen::Vector3d::UnitZ().cross(back).normalized();
  f.light = (0.45 * back - 0.55 * right + 1.3 * Eigen::Vector3d::UnitZ()).normalized();
  CameraView light_cam;
  light_cam.target = centre;
  light_cam.eye = centre + 2.0 * radius * f.light;
  light_cam.up = std::abs(f.light.z()) > 0.99 ? Eigen::Vector3d::UnitY() : Eigen::Vector3d::UnitZ();
  Eigen::Matrix4d ortho = Eigen::Matrix4d::Identity();
  ortho(0, 0) = ortho(1, 1) = 1.0 / radius;
  ortho(2, 2) = -1.0 / radius;  // depth over [radius, 3 radius] along the light
  ortho(2, 3) = -2.0;
  f.light_matrix = ortho * viewMatrix(light_cam);
  f.grid = view.grid_spacing > 0.0 ? view.grid_spacing : niceGridSpacing(all);
  return f;
}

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
  bool has_body = false;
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

  // The frame's steps, in the order render() takes them.
  /// Each state's surface (strain colours when range > 0); returns each one's bounds.
  std::vector<Eigen::AlignedBox3d> uploadStates(const std::vector<LatticeDrawing>& states,
                                                double strain_range);
  void uploadGround(const FrameSetup& f);
  void shadowPass(const FrameSetup& f, const std::vector<LatticeDrawing>& states);
  void backgroundPass(int w, int h);
  void sceneUniforms(const FrameSetup& f, const View& view);
  void opaquePass(const std::vector<LatticeDrawing>& states);
  void groundPass(const View& view);
  void transparentPass(const View& view, const std::vector<LatticeDrawing>& states,
                       const std::vector<Eigen::AlignedBox3d>& state_boxes);
  void readBack(int w, int h, Image& out);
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
       {std::tuple{&impl->scene_program, shaders::kSceneVertex, shaders::kSceneFragment, "scene"},
        std::tuple{&impl->depth_program, shaders::kDepthVertex, shaders::kDepthFragment, "shadow"},
        std::tuple{&impl->background_program, shaders::kBackgroundVertex,
                   shaders::kBackgroundFragment, "background"}}) {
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

void SceneRenderer::setBody(const BodyGrid& body) {
  impl_->has_body = true;
  impl_->surface = latticeSurface(body);
  for (GpuMesh& m : impl_->lattice_meshes)
    m.indices = 0;  // another topology: every slot uploads its triangles again
}

// ---- the frame, pass by pass ----

std::vector<Eigen::AlignedBox3d> SceneRenderer::Impl::uploadStates(
    const std::vector<LatticeDrawing>& states, double strain_range) {
  const bool strain = strain_range > 0.0 && has_body;
  while (lattice_meshes.size() < states.size())
    lattice_meshes.push_back(makeMesh());
  std::vector<Eigen::AlignedBox3d> state_boxes(states.size());
  if (has_body) {
    Eigen::MatrixX3f V, N, C;
    for (size_t s = 0; s < states.size(); ++s) {
      surfaceGeometry(surface, states[s].X, V, N);
      if (strain) {
        const Eigen::VectorXd& e = states[s].values;
        assert(e.size() == states[s].X.rows());
        C.resize(V.rows(), 3);
        for (Eigen::Index i = 0; i < V.rows(); ++i)
          C.row(i) =
              strainColour(e[surface.mass[static_cast<size_t>(i)]], strain_range).transpose();
      }
      const bool first_upload = lattice_meshes[s].indices == 0;
      upload(lattice_meshes[s], V, N, strain ? &C : nullptr, states[s].colour, &surface.grid,
             first_upload ? &surface.F : nullptr);
      for (Eigen::Index i = 0; i < V.rows(); ++i)
        state_boxes[s].extend(V.row(i).transpose().cast<double>());
    }
  }
  return state_boxes;
}

void SceneRenderer::Impl::uploadGround(const FrameSetup& f) {
  Eigen::MatrixX3f V(4, 3), N(4, 3);
  const float R = static_cast<float>(4.0 * f.radius);
  const float cx = static_cast<float>(f.centre.x()), cy = static_cast<float>(f.centre.y());
  const float z = static_cast<float>(f.ground_z);
  V << cx - R, cy - R, z, cx + R, cy - R, z, cx + R, cy + R, z, cx - R, cy + R, z;
  N.rowwise() = Eigen::RowVector3f(0, 0, 1);
  Eigen::MatrixX3i F(2, 3);
  F << 0, 1, 2, 0, 2, 3;
  upload(ground, V, N, nullptr, Eigen::Vector3f(0.97f, 0.97f, 0.96f), nullptr,
         ground.indices ? nullptr : &F);
}

/// Opaque things only, into the shadow map from the light.
void SceneRenderer::Impl::shadowPass(const FrameSetup& f,
                                     const std::vector<LatticeDrawing>& states) {
  ensureShadowMap();
  gl.BindFramebuffer(GL_FRAMEBUFFER, shadow_fbo);
  gl.Viewport(0, 0, settings.shadow_size, settings.shadow_size);
  gl.Enable(GL_DEPTH_TEST);
  gl.DepthMask(GL_TRUE);
  gl.Clear(GL_DEPTH_BUFFER_BIT);
  gl.Disable(GL_CULL_FACE);
  gl.Enable(GL_POLYGON_OFFSET_FILL);
  gl.PolygonOffset(2.0f, 4.0f);
  gl.UseProgram(depth_program);
  setMatrix(depth_program, "u_light_matrix", f.light_matrix);
  for (const auto& o : obstacles) {
    if (o.opacity >= 0.999f && o.casts_shadow)
      draw(o.mesh);
  }
  for (size_t s = 0; s < states.size(); ++s) {
    if (states[s].opacity >= 0.999f && has_body)
      draw(lattice_meshes[s]);
  }
  gl.Disable(GL_POLYGON_OFFSET_FILL);
}

void SceneRenderer::Impl::backgroundPass(int w, int h) {
  gl.BindFramebuffer(GL_FRAMEBUFFER, msaa_fbo);
  gl.Viewport(0, 0, w, h);
  gl.Enable(GL_MULTISAMPLE);
  gl.Disable(GL_DEPTH_TEST);
  gl.DepthMask(GL_TRUE);
  gl.Disable(GL_BLEND);
  gl.Clear(GL_DEPTH_BUFFER_BIT);
  gl.UseProgram(background_program);
  gl.BindVertexArray(empty_vao);
  gl.DrawArrays(GL_TRIANGLES, 0, 3);
}

void SceneRenderer::Impl::sceneUniforms(const FrameSetup& f, const View& view) {
  // The background wrote alpha 1; nothing after it changes alpha, so the image stays opaque.
  gl.ColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_FALSE);
  gl.Enable(GL_DEPTH_TEST);
  gl.DepthFunc(GL_LEQUAL);
  const unsigned p = scene_program;
  gl.UseProgram(p);
  setMatrix(p, "u_view_projection", f.view_projection);
  setMatrix(p, "u_light_matrix", f.light_matrix);
  setVec3(p, "u_eye", view.camera.eye);
  setVec3(p, "u_light_dir", f.light);
  setVec3(p, "u_ground_centre", Eigen::Vector3d(f.centre.x(), f.centre.y(), f.ground_z));
  gl.Uniform1f(uniform(p, "u_ground_fade0"), static_cast<float>(1.2 * f.radius));
  gl.Uniform1f(uniform(p, "u_ground_fade1"), static_cast<float>(3.5 * f.radius));
  gl.Uniform1f(uniform(p, "u_ground_band"), static_cast<float>(1e-3 * f.radius));
  gl.Uniform1f(uniform(p, "u_grid"), static_cast<float>(f.grid));
  gl.Uniform1i(uniform(p, "u_lines"), view.lattice_lines ? 1 : 0);
  gl.Uniform1i(uniform(p, "u_shadows"), settings.shadows ? 1 : 0);
  gl.Uniform1f(uniform(p, "u_shadow_texel"), 1.0f / static_cast<float>(settings.shadow_size));
  // Shadow lookups start a texel and a half off the surface, along its normal: no acne.
  gl.Uniform1f(uniform(p, "u_normal_offset"),
               static_cast<float>(3.0 * f.radius / settings.shadow_size));
  gl.ActiveTexture(GL_TEXTURE0);
  gl.BindTexture(GL_TEXTURE_2D, settings.shadows ? shadow_texture : 0);
  gl.Uniform1i(uniform(p, "u_shadow_map"), 0);
}

void SceneRenderer::Impl::opaquePass(const std::vector<LatticeDrawing>& states) {
  const int mode = uniform(scene_program, "u_mode");
  const int opacity = uniform(scene_program, "u_opacity");
  // Opaque obstacles and states (culled: every surface here is closed and outward-facing).
  gl.Enable(GL_CULL_FACE);
  gl.CullFace(GL_BACK);
  gl.Uniform1f(opacity, 1.0f);
  gl.Uniform1i(mode, 0);
  for (const auto& o : obstacles) {
    if (o.opacity >= 0.999f)
      draw(o.mesh);
  }
  gl.Uniform1i(mode, 1);
  for (size_t s = 0; s < states.size(); ++s) {
    if (states[s].opacity >= 0.999f && has_body)
      draw(lattice_meshes[s]);
  }
}

void SceneRenderer::Impl::groundPass(const View& view) {
  const int mode = uniform(scene_program, "u_mode");
  const int opacity = uniform(scene_program, "u_opacity");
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
    draw(ground);
    gl.DepthMask(GL_TRUE);
    gl.Disable(GL_POLYGON_OFFSET_FILL);
  }
}

void SceneRenderer::Impl::transparentPass(const View& view,
                                          const std::vector<LatticeDrawing>& states,
                                          const std::vector<Eigen::AlignedBox3d>& state_boxes) {
  const int mode = uniform(scene_program, "u_mode");
  const int opacity = uniform(scene_program, "u_opacity");
  // See-through things, back to front.
  struct Item {
    double depth;
    int obstacle;  // −1: a lattice state
    size_t state;
  };
  std::vector<Item> items;
  const Eigen::Vector3d forward = (view.camera.target - view.camera.eye).normalized();
  for (size_t i = 0; i < obstacles.size(); ++i) {
    if (obstacles[i].opacity < 0.999f)
      items.push_back(
          {(obstacles[i].box.center() - view.camera.eye).dot(forward), static_cast<int>(i), 0});
  }
  for (size_t s = 0; s < states.size(); ++s) {
    if (states[s].opacity < 0.999f && has_body)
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
      gl.Uniform1f(opacity, obstacles[static_cast<size_t>(it.obstacle)].opacity);
      draw(obstacles[static_cast<size_t>(it.obstacle)].mesh);
      gl.DepthMask(GL_TRUE);
    } else {
      // Nearest layer only: depth first, then colour where it is equal.
      gl.Enable(GL_CULL_FACE);
      gl.ColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
      draw(lattice_meshes[it.state]);
      gl.ColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_FALSE);
      gl.DepthMask(GL_FALSE);
      // Pulled a little towards the camera: llvmpipe's depth-only and colour passes need not
      // round the same depth alike, and the colour pass must pass where the depth pass wrote.
      gl.Enable(GL_POLYGON_OFFSET_FILL);
      gl.PolygonOffset(-1.0f, -2.0f);
      gl.Uniform1i(mode, 1);
      gl.Uniform1f(opacity, states[it.state].opacity);
      draw(lattice_meshes[it.state]);
      gl.Disable(GL_POLYGON_OFFSET_FILL);
      gl.DepthMask(GL_TRUE);
    }
  }
  gl.Disable(GL_BLEND);
  gl.ColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
}

void SceneRenderer::Impl::readBack(int w, int h, Image& out) {
  // Resolve the samples, read back, flip to top-down rows.
  gl.BindFramebuffer(GL_READ_FRAMEBUFFER, msaa_fbo);
  gl.BindFramebuffer(GL_DRAW_FRAMEBUFFER, resolve_fbo);
  gl.BlitFramebuffer(0, 0, w, h, 0, 0, w, h, GL_COLOR_BUFFER_BIT, GL_NEAREST);
  gl.BindFramebuffer(GL_READ_FRAMEBUFFER, resolve_fbo);
  gl.PixelStorei(GL_PACK_ALIGNMENT, 1);
  pixels.resize(std::size_t(w) * h * 4);
  gl.ReadPixels(0, 0, w, h, GL_RGBA, GL_UNSIGNED_BYTE, pixels.data());
  out.width = w;
  out.height = h;
  out.rgba.resize(pixels.size());  // reused between frames: no fresh pages to fault in
  const std::size_t row = std::size_t(w) * 4;
  for (int y = 0; y < h; ++y)
    std::memcpy(out.rgba.data() + std::size_t(y) * row,
                pixels.data() + std::size_t(h - 1 - y) * row, row);
}

void SceneRenderer::render(const View& view, const std::vector<LatticeDrawing>& states,
                           Image& out) {
  Impl& r = *impl_;
  const Stopwatch draw;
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
  const std::vector<Eigen::AlignedBox3d> state_boxes = r.uploadStates(states, view.strain_range);
  const FrameSetup frame = frameSetup(view, w, h);
  r.uploadGround(frame);
  if (r.settings.shadows)
    r.shadowPass(frame, states);
  r.backgroundPass(w, h);
  r.sceneUniforms(frame, view);
  r.opaquePass(states);
  r.groundPass(view);
  r.transparentPass(view, states, state_boxes);
  r.gl.Finish();
  timings_.draw = draw.seconds();
  const Stopwatch readback;
  r.readBack(w, h, out);
  timings_.readback = readback.seconds();
}

Image SceneRenderer::render(const View& view, const std::vector<LatticeDrawing>& states) {
  Image image;
  render(view, states, image);
  return image;
}

}  // namespace defvol::render
