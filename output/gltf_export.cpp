#include "output/gltf_export.h"

#include <tiny_gltf.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <sstream>

#include "core/atomic_file.h"

namespace defvol {

namespace {

using RowsX3f = Eigen::Matrix<float, Eigen::Dynamic, 3, Eigen::RowMajor>;

// A GLB states its length in 32 bits (4.29e9 bytes); what binaryBytes estimates stays under it.
constexpr double kMaxBinaryBytes = 4.0e9;

constexpr int kArrayBuffer = TINYGLTF_TARGET_ARRAY_BUFFER;
constexpr int kIndexBuffer = TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER;
constexpr int kNoTarget = 0;

/// sRGB (what the scenario and the renderer use) to the linear values glTF's base colours and
/// vertex colours hold.
float linearFromSrgb(float c) {
  return c <= 0.04045f ? c / 12.92f : std::pow((c + 0.055f) / 1.055f, 2.4f);
}

/// defvol's +Z up to glTF's +Y up: (x, y, z) -> (x, z, -y), a rotation (no mirror), so triangle
/// winding and outward normals stay as they were.
///   P  #V by 3 (+Z up)
RowsX3f yUp(const Eigen::MatrixX3f& P) {
  RowsX3f Q(P.rows(), 3);
  Q.col(0) = P.col(0);
  Q.col(1) = P.col(2);
  Q.col(2) = -P.col(1);
  return Q;
}

/// Unit normals, +Y up. A zero or non-finite normal (a degenerate triangle of a mesh file) gets
/// +Y: glTF requires unit normals and the triangle has no area to shade.
RowsX3f unitNormalsYUp(const Eigen::MatrixX3f& N) {
  RowsX3f Q = yUp(N);
  for (Eigen::Index i = 0; i < Q.rows(); ++i) {
    const float len = Q.row(i).norm();
    if (std::isfinite(len) && len > 1e-12f)
      Q.row(i) /= len;
    else
      Q.row(i) << 0.0f, 1.0f, 0.0f;
  }
  return Q;
}

RowsX3f linearColours(const Eigen::MatrixX3f& C) {
  RowsX3f L(C.rows(), 3);
  for (Eigen::Index i = 0; i < C.rows(); ++i)
    for (int k = 0; k < 3; ++k)
      L(i, k) = linearFromSrgb(std::clamp(C(i, k), 0.0f, 1.0f));
  return L;
}

// ---- checks ----

Status checkMesh(const std::string& what, const Eigen::MatrixX3f& V, const Eigen::MatrixX3f& N,
                 const Eigen::MatrixX3i& F) {
  if (V.rows() == 0 || F.rows() == 0)
    return Error{what + " has no triangles: nothing to export"};
  if (N.rows() != V.rows())
    return Error{what + " has " + std::to_string(N.rows()) + " normals for " +
                 std::to_string(V.rows()) + " vertices"};
  if (!V.allFinite())
    return Error{what + " has a non-finite vertex position (NaN or infinity)"};
  if (F.minCoeff() < 0 || F.maxCoeff() >= V.rows())
    return Error{what + " has a triangle index outside its " + std::to_string(V.rows()) +
                 " vertices"};
  return Ok{};
}

Status checkScene(const GltfScene& s) {
  const GltfSurfaceFrames& f = s.surface;
  if (f.V.empty())
    return Error{"no frames to export (the path has no states)"};
  if (!(std::isfinite(s.fps) && s.fps > 0.0))
    return Error{"frames per second must be a positive number, not " + formatNumber(s.fps)};
  if (f.N.size() != f.V.size() || (!f.C.empty() && f.C.size() != f.V.size()))
    return Error{"the lattice's frames have unequal numbers of positions, normals and colours"};
  for (size_t k = 0; k < f.V.size(); ++k) {
    const std::string what = "lattice frame " + std::to_string(k);
    if (f.V[k].rows() != f.V[0].rows())
      return Error{what + " has " + std::to_string(f.V[k].rows()) + " vertices, frame 0 " +
                   std::to_string(f.V[0].rows())};
    if (auto ok = checkMesh(what, f.V[k], f.N[k], f.F); !ok)
      return ok;
    if (!f.C.empty() && (f.C[k].rows() != f.V[k].rows() || !f.C[k].allFinite()))
      return Error{what + ": one finite colour per vertex expected"};
  }
  for (size_t i = 0; i < s.obstacles.size(); ++i) {
    const GltfObstacle& o = s.obstacles[i];
    const std::string what = "obstacle " + std::to_string(i + 1) +
                             (o.name.empty() ? std::string() : " (" + o.name + ")");
    if (auto ok = checkMesh(what, o.mesh.V, o.mesh.N, o.mesh.F); !ok)
      return ok;
  }
  return Ok{};
}

/// The binary chunk's size before it is built, to refuse a file glTF cannot hold.
double binaryBytes(const GltfScene& s) {
  double bytes = 0.0;
  for (const GltfObstacle& o : s.obstacles)  // positions, normals, indices
    bytes += 4.0 * 3 * (2.0 * double(o.mesh.V.rows()) + double(o.mesh.F.rows()));
  const double frames = double(s.surface.V.size());
  bytes += frames * 4.0 * 3 * double(s.surface.V[0].rows()) * (s.surface.C.empty() ? 2 : 3);
  bytes += 4.0 * 3 * double(s.surface.F.rows()) + frames * 4 * 3 * 4;  // indices, animation
  // The JSON chunk: under 2 kB per frame or obstacle (its accessors, views, mesh, node, channel).
  return bytes + 2000.0 * (frames + double(s.obstacles.size()));
}

// ---- the container ----

/// Appends bytes to the one buffer as a new buffer view; returns its index.
int addView(tinygltf::Model& m, const void* bytes, size_t length, int target) {
  std::vector<unsigned char>& data = m.buffers[0].data;
  while (data.size() % 4 != 0)  // every accessor here has 4-byte components
    data.push_back(0);
  tinygltf::BufferView view;
  view.buffer = 0;
  view.byteOffset = data.size();
  view.byteLength = length;
  view.target = target;
  const auto* p = static_cast<const unsigned char*>(bytes);
  data.insert(data.end(), p, p + length);
  m.bufferViews.push_back(view);
  return int(m.bufferViews.size()) - 1;
}

/// A float accessor of `count` elements of `type` (SCALAR or VEC3) in its own buffer view, with
/// its bounds when `bounds` (glTF requires them on POSITION and animation inputs).
int addFloats(tinygltf::Model& m, const float* values, size_t count, int type, int target,
              bool bounds) {
  const int width = type == TINYGLTF_TYPE_VEC3 ? 3 : 1;
  tinygltf::Accessor a;
  a.bufferView = addView(m, values, count * width * sizeof(float), target);
  a.componentType = TINYGLTF_COMPONENT_TYPE_FLOAT;
  a.type = type;
  a.count = count;
  if (bounds) {
    a.minValues.assign(width, std::numeric_limits<double>::infinity());
    a.maxValues.assign(width, -std::numeric_limits<double>::infinity());
    for (size_t i = 0; i < count; ++i)
      for (int k = 0; k < width; ++k) {
        a.minValues[k] = std::min(a.minValues[k], double(values[i * width + k]));
        a.maxValues[k] = std::max(a.maxValues[k], double(values[i * width + k]));
      }
  }
  m.accessors.push_back(a);
  return int(m.accessors.size()) - 1;
}

int addVec3(tinygltf::Model& m, const RowsX3f& P, bool bounds) {
  return addFloats(m, P.data(), size_t(P.rows()), TINYGLTF_TYPE_VEC3, kArrayBuffer, bounds);
}

///   F  #F by 3 vertex indices
int addIndices(tinygltf::Model& m, const Eigen::MatrixX3i& F) {
  std::vector<std::uint32_t> idx(size_t(F.size()));
  for (Eigen::Index t = 0; t < F.rows(); ++t)
    for (int k = 0; k < 3; ++k)
      idx[size_t(3 * t + k)] = std::uint32_t(F(t, k));
  tinygltf::Accessor a;
  a.bufferView = addView(m, idx.data(), idx.size() * sizeof(std::uint32_t), kIndexBuffer);
  a.componentType = TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT;
  a.type = TINYGLTF_TYPE_SCALAR;
  a.count = idx.size();
  m.accessors.push_back(a);
  return int(m.accessors.size()) - 1;
}

/// A metal-free, fairly rough material: the renderer's plastic look.
int addMaterial(tinygltf::Model& m, const std::string& name, const Eigen::Vector3f& srgb,
                float opacity) {
  tinygltf::Material mat;
  mat.name = name;
  mat.pbrMetallicRoughness.baseColorFactor = {linearFromSrgb(srgb.x()), linearFromSrgb(srgb.y()),
                                              linearFromSrgb(srgb.z()), opacity};
  mat.pbrMetallicRoughness.metallicFactor = 0.0;
  mat.pbrMetallicRoughness.roughnessFactor = 0.6;
  if (opacity < 1.0f) {
    // The renderer draws see-through obstacles from both sides, without culling.
    mat.alphaMode = "BLEND";
    mat.doubleSided = true;
  }
  m.materials.push_back(mat);
  return int(m.materials.size()) - 1;
}

/// A mesh of one triangle primitive; returns its index.
int addMesh(tinygltf::Model& m, const std::string& name, int position, int normal, int colour,
            int indices, int material) {
  tinygltf::Primitive p;
  p.attributes["POSITION"] = position;
  p.attributes["NORMAL"] = normal;
  if (colour >= 0)
    p.attributes["COLOR_0"] = colour;
  p.indices = indices;
  p.material = material;
  p.mode = TINYGLTF_MODE_TRIANGLES;
  tinygltf::Mesh mesh;
  mesh.name = name;
  mesh.primitives.push_back(p);
  m.meshes.push_back(mesh);
  return int(m.meshes.size()) - 1;
}

int addNode(tinygltf::Model& m, const std::string& name, int mesh) {
  tinygltf::Node n;
  n.name = name;
  n.mesh = mesh;
  m.nodes.push_back(n);
  return int(m.nodes.size()) - 1;
}

void addObstacles(tinygltf::Model& m, const std::vector<GltfObstacle>& obstacles) {
  for (size_t i = 0; i < obstacles.size(); ++i) {
    const GltfObstacle& o = obstacles[i];
    const std::string name = o.name.empty() ? "obstacle " + std::to_string(i + 1) : o.name;
    const int material = addMaterial(m, name, o.colour, o.opacity);
    const int pos = addVec3(m, yUp(o.mesh.V), true);
    const int nrm = addVec3(m, unitNormalsYUp(o.mesh.N), false);
    const int mesh = addMesh(m, name, pos, nrm, -1, addIndices(m, o.mesh.F), material);
    m.scenes[0].nodes.push_back(addNode(m, name, mesh));
  }
}

std::string frameName(size_t k) {
  char buf[48];
  std::snprintf(buf, sizeof buf, "frame %04zu", k);
  return buf;
}

/// One node per frame under a "lattice" node, each with its own mesh; all share the indices.
/// Frame 0 is shown (scale 1) and the others hidden (scale 0) for a viewer that does not play
/// the animation. Returns the frame nodes.
std::vector<int> addSurfaceFrames(tinygltf::Model& m, const GltfSurfaceFrames& f) {
  const bool coloured = !f.C.empty();
  const int material =
      addMaterial(m, "lattice", coloured ? Eigen::Vector3f::Ones() : f.colour, 1.0f);
  const int indices = addIndices(m, f.F);
  std::vector<int> nodes;
  for (size_t k = 0; k < f.V.size(); ++k) {
    const int pos = addVec3(m, yUp(f.V[k]), true);
    const int nrm = addVec3(m, unitNormalsYUp(f.N[k]), false);
    const int col = coloured ? addVec3(m, linearColours(f.C[k]), false) : -1;
    const std::string name = "lattice " + frameName(k);
    nodes.push_back(addNode(m, name, addMesh(m, name, pos, nrm, col, indices, material)));
    const double s = k == 0 ? 1.0 : 0.0;
    m.nodes.back().scale = {s, s, s};
  }
  tinygltf::Node lattice;
  lattice.name = "lattice";
  lattice.children = nodes;
  m.nodes.push_back(lattice);
  m.scenes[0].nodes.push_back(int(m.nodes.size()) - 1);
  return nodes;
}

/// Frame k's node: scale 1 from k / fps until (k + 1) / fps, 0 otherwise (STEP). It starts at
/// time 0 so every channel covers the whole time line; the last frame holds until K / fps, so
/// the clip lasts K / fps like the MP4 of the same K frames and a looping player shows each
/// frame for 1 / fps.
void addFrameChannel(tinygltf::Model& m, tinygltf::Animation& anim, int node, size_t k,
                     size_t frames, double fps) {
  std::vector<float> times;
  std::vector<float> scales;
  const auto key = [&](double t, float s) {
    times.push_back(float(t));
    scales.insert(scales.end(), {s, s, s});
  };
  if (k > 0)
    key(0.0, 0.0f);
  key(double(k) / fps, 1.0f);
  key(double(k + 1) / fps, k + 1 == frames ? 1.0f : 0.0f);
  tinygltf::AnimationSampler sampler;
  sampler.input = addFloats(m, times.data(), times.size(), TINYGLTF_TYPE_SCALAR, kNoTarget, true);
  sampler.output = addFloats(m, scales.data(), times.size(), TINYGLTF_TYPE_VEC3, kNoTarget, false);
  sampler.interpolation = "STEP";
  anim.samplers.push_back(sampler);
  tinygltf::AnimationChannel channel;
  channel.sampler = int(anim.samplers.size()) - 1;
  channel.target_node = node;
  channel.target_path = "scale";
  anim.channels.push_back(channel);
}

void addAnimation(tinygltf::Model& m, const std::vector<int>& frame_nodes, double fps) {
  tinygltf::Animation anim;
  anim.name = "path";
  for (size_t k = 0; k < frame_nodes.size(); ++k)
    addFrameChannel(m, anim, frame_nodes[k], k, frame_nodes.size(), fps);
  // For tools that read the file back: the frame count and rate the channels encode.
  tinygltf::Value::Object extras;
  extras["frames"] = tinygltf::Value(int(frame_nodes.size()));
  extras["fps"] = tinygltf::Value(fps);
  anim.extras = tinygltf::Value(extras);
  m.animations.push_back(anim);
}

tinygltf::Model model(const GltfScene& s) {
  tinygltf::Model m;
  m.asset.version = "2.0";
  m.asset.generator = "defvol";
  m.buffers.resize(1);
  m.scenes.resize(1);
  m.scenes[0].name = "defvol path";
  m.defaultScene = 0;
  addObstacles(m, s.obstacles);
  addAnimation(m, addSurfaceFrames(m, s.surface), s.fps);
  return m;
}

}  // namespace

Result<std::string> glbBytes(const GltfScene& scene) {
  if (auto ok = checkScene(scene); !ok)
    return ok.error();
  const double bytes = binaryBytes(scene);
  if (bytes > kMaxBinaryBytes) {
    return Error{"the glTF file would hold " + formatNumber(bytes / 1e9) +
                 " GB, more than a .glb can (4 GiB): ask for fewer frames (--frames)"};
  }
  const tinygltf::Model m = model(scene);
  tinygltf::TinyGLTF writer;
  std::ostringstream out;
  if (!writer.WriteGltfSceneToStream(&m, out, false, true) || !out)
    return Error{"tinygltf could not serialize the scene"};
  return out.str();
}

Status writeGlb(const GltfScene& scene, const std::string& path) {
  Result<std::string> bytes = glbBytes(scene);
  if (!bytes)
    return Error{path + ": " + bytes.error().message};
  return writeFileAtomically(path, bytes.value());
}

}  // namespace defvol
