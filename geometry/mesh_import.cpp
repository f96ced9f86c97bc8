#include "geometry/mesh_import.h"

#include <assimp/DefaultIOSystem.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <assimp/Importer.hpp>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <sstream>
#include <utility>
#include <vector>

#include "core/child_process.h"
#include "core/parse_number.h"

namespace defvol {

bool isClosed(const TriangleMesh& mesh) {
  if (mesh.F.rows() == 0)
    return false;
  std::map<std::pair<int, int>, int> edges;
  for (int f = 0; f < mesh.F.rows(); ++f)
    for (int e = 0; e < 3; ++e) {
      const int a = mesh.F(f, e), b = mesh.F(f, (e + 1) % 3);
      ++edges[{std::min(a, b), std::max(a, b)}];
    }
  for (const auto& [edge, count] : edges)
    if (count != 2)
      return false;
  return true;
}

int zeroAreaFaces(const TriangleMesh& mesh) {
  int count = 0;
  for (int f = 0; f < mesh.F.rows(); ++f) {
    const Eigen::Vector3d a = mesh.V.row(mesh.F(f, 0)), b = mesh.V.row(mesh.F(f, 1)),
                          c = mesh.V.row(mesh.F(f, 2));
    const Eigen::Vector3d u = b - a, v = c - a;
    // Twice the area against the longer edge squared: zero for collinear corners.
    if (u.cross(v).norm() <= 1e-12 * std::max(u.squaredNorm(), v.squaredNorm()))
      ++count;
  }
  return count;
}

namespace {

/// What the file states about its frame, from its extension and, for COLLADA, its header.
Result<MeshFrame> statedFrame(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  if (!ext.empty())
    ext.erase(0, 1);
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (ext == "dae")
    return readColladaFrame(path);
  MeshFrame frame;
  if (ext == "gltf" || ext == "glb") {
    frame.format = "glTF";
    frame.up = UpAxis::kY;
    frame.up_by_default = true;
    return frame;
  }
  for (char c : ext)
    frame.format += static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  if (frame.format.empty())
    frame.format = "mesh";
  return frame;
}

/// assimp's file access, limited to regular files: a mesh names other files (an OBJ's mtllib,
/// a glTF's buffers, a COLLADA's images), and opening a FIFO or a device among them would hang or
/// read forever. Such a file is treated as missing, which assimp reports or skips.
class RegularFilesOnly : public Assimp::DefaultIOSystem {
 public:
  bool Exists(const char* file) const override {
    std::error_code ec;
    return std::filesystem::is_regular_file(file, ec);
  }
  Assimp::IOStream* Open(const char* file, const char* mode) override {
    return Exists(file) ? DefaultIOSystem::Open(file, mode) : nullptr;
  }
};

/// The first vertex that is not finite, as "vertex N (x, y, z)", or "".
std::string nonFiniteVertex(const std::vector<Eigen::Vector3d>& vertices) {
  for (size_t i = 0; i < vertices.size(); ++i)
    if (!vertices[i].allFinite()) {
      std::ostringstream text;
      text << "vertex " << i + 1 << " (" << vertices[i].x() << ", " << vertices[i].y() << ", "
           << vertices[i].z() << ")";
      return text.str();
    }
  return "";
}

/// An OBJ's first vertex line ("v x y z") holding a coordinate that is not a finite number,
/// as "line N: ...", or "". assimp reads "nan" in an OBJ as 0, so the file itself is read.
std::string nonFiniteObjVertex(const std::string& path) {
  std::ifstream in(path);
  std::string line;
  for (long n = 1; std::getline(in, line); ++n) {
    if (line.size() < 2 || line[0] != 'v' || (line[1] != ' ' && line[1] != '\t'))
      continue;
    std::istringstream fields(line.substr(2));
    std::string token;
    for (int axis = 0; axis < 3 && fields >> token; ++axis) {
      const std::optional<double> x = parseNumber(token);
      if (!x || !std::isfinite(*x))
        return "line " + std::to_string(n) + ": coordinate '" + token + "'";
    }
  }
  return "";
}

bool isObj(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return std::tolower(c); });
  return ext == ".obj";
}

/// What assimp read: positions in the file's frame turned Z up, and triangles.
struct Triangles {
  std::vector<Eigen::Vector3d> vertices;
  std::vector<Eigen::Vector3i> faces;
};

/// The triangles of the mesh file at `path` through assimp, or assimp's error.
Result<Triangles> readTriangles(const std::string& path, bool y_up) {
  Assimp::Importer importer;
  importer.SetIOHandler(new RegularFilesOnly);  // the importer owns and deletes it
  // Only positions matter here. Dropping the rest first lets JoinIdenticalVertices weld the
  // corners that STL's per-facet normals (or OBJ's texture coordinates) keep apart, so that a
  // closed surface comes out closed.
  importer.SetPropertyInteger(AI_CONFIG_PP_RVC_FLAGS,
                              aiComponent_NORMALS | aiComponent_TANGENTS_AND_BITANGENTS |
                                  aiComponent_COLORS | aiComponent_TEXCOORDS |
                                  aiComponent_BONEWEIGHTS | aiComponent_MATERIALS);
  // The importer owns the scene; it is released with the importer (RAII).
  const aiScene* scene = importer.ReadFile(
      path, aiProcess_RemoveComponent | aiProcess_Triangulate | aiProcess_JoinIdenticalVertices |
                aiProcess_PreTransformVertices | aiProcess_SortByPType);
  if (!scene || !scene->mRootNode) {
    const std::string why = importer.GetErrorString();
    // A file of bare vertices (or lines only) reads fine but leaves PreTransformVertices with
    // nothing to keep; say what that means for the user.
    if (why.find("No output meshes") != std::string::npos)
      return Error{"mesh " + path + " has no triangles (assimp: " + why + ")"};
    return Error{"cannot read mesh " + path + ": " + why};
  }
  Triangles out;
  std::vector<Eigen::Vector3d>& vertices = out.vertices;
  std::vector<Eigen::Vector3i>& faces = out.faces;
  for (unsigned m = 0; m < scene->mNumMeshes; ++m) {
    const aiMesh* mesh = scene->mMeshes[m];
    const int base = static_cast<int>(vertices.size());
    for (unsigned v = 0; v < mesh->mNumVertices; ++v) {
      const aiVector3D& p = mesh->mVertices[v];
      if (y_up)
        vertices.emplace_back(p.x, -p.z, p.y);
      else
        vertices.emplace_back(p.x, p.y, p.z);
    }
    for (unsigned f = 0; f < mesh->mNumFaces; ++f) {
      const aiFace& face = mesh->mFaces[f];
      if (face.mNumIndices != 3)
        continue;  // points and lines carry no surface
      faces.emplace_back(base + static_cast<int>(face.mIndices[0]),
                         base + static_cast<int>(face.mIndices[1]),
                         base + static_cast<int>(face.mIndices[2]));
    }
  }
  return out;
}

/// Triangles (or an error) as bytes through the child's pipe, and back.
std::string toBytes(const Result<Triangles>& r) {
  if (!r)
    return "E" + r.error().message;
  const auto put = [](std::string& b, const void* data, size_t n) {
    b.append(static_cast<const char*>(data), n);
  };
  std::string b = "T";
  const std::uint64_t nv = r.value().vertices.size(), nf = r.value().faces.size();
  put(b, &nv, sizeof nv);
  for (const Eigen::Vector3d& v : r.value().vertices)
    put(b, v.data(), 3 * sizeof(double));
  put(b, &nf, sizeof nf);
  for (const Eigen::Vector3i& f : r.value().faces)
    put(b, f.data(), 3 * sizeof(int));
  return b;
}

Result<Triangles> fromBytes(const std::string& b) {
  if (!b.empty() && b[0] == 'E')
    return Error{b.substr(1)};
  size_t at = 1;
  const auto get = [&](void* data, size_t n) {
    if (at + n > b.size())
      return false;
    std::memcpy(data, b.data() + at, n);
    at += n;
    return true;
  };
  Triangles t;
  std::uint64_t nv = 0, nf = 0;
  bool ok = !b.empty() && b[0] == 'T' && get(&nv, sizeof nv) && nv <= b.size();
  for (std::uint64_t i = 0; ok && i < nv; ++i)
    ok = get(t.vertices.emplace_back().data(), 3 * sizeof(double));
  ok = ok && get(&nf, sizeof nf) && nf <= b.size();
  for (std::uint64_t i = 0; ok && i < nf; ++i)
    ok = get(t.faces.emplace_back().data(), 3 * sizeof(int));
  if (!ok || at != b.size())
    return Error{"the mesh importer's child process sent a truncated reply"};
  return t;
}

}  // namespace

Result<ImportedMesh> loadMesh(const std::string& path, std::uintmax_t max_bytes) {
  if (!std::filesystem::is_regular_file(path)) {
    return Error{"mesh file " + path + " does not exist (paths are relative to the scenario file)"};
  }
  std::error_code ec;
  if (const std::uintmax_t bytes = std::filesystem::file_size(path, ec); !ec && bytes > max_bytes)
    return Error{"mesh " + path + " is " + std::to_string(bytes) + " bytes, above the cap of " +
                 std::to_string(max_bytes) +
                 " bytes; decimate it (e.g. Blender's Decimate modifier), or raise the cap "
                 "(scenario key caps.mesh_megabytes)"};
  Result<MeshFrame> frame = statedFrame(path);
  if (!frame)
    return frame.error();
  if (isObj(path))
    if (const std::string bad = nonFiniteObjVertex(path); !bad.empty())
      return Error{"mesh " + path + ", " + bad + " is not a finite number; fix or remove it"};
  // assimp 5.2 brings every COLLADA file to Y up (it turns the root node of a Z_UP or X_UP file)
  // and applies <unit meter>, and leaves glTF in its Y up. It keeps no record of what the file
  // said (the scene metadata holds no up axis or unit for COLLADA), hence readColladaFrame. So
  // both formats arrive Y up, and one turn, +90 degrees about x, makes them Z up: a Z_UP file
  // comes back exactly as written, since assimp's turn and ours are signed permutations.
  const bool y_up = frame.value().up != UpAxis::kUnstated;
  ImportedMesh out;
  out.frame = std::move(frame).value();
  // In a child process: assimp dereferences null on some malformed files (tools/fuzz.sh mesh found
  // a COLLADA float_array shorter than its accessor), and that must end the child, not defvol.
  Result<std::string> bytes = runInChildProcess([&] { return toBytes(readTriangles(path, y_up)); });
  if (!bytes)
    return Error{"cannot read mesh " + path + ": the importer (assimp) " + bytes.error().message +
                 " on it; the file is malformed: re-export it"};
  Result<Triangles> read = fromBytes(bytes.value());
  if (!read)
    return read.error();
  std::vector<Eigen::Vector3d>& vertices = read.value().vertices;
  std::vector<Eigen::Vector3i>& faces = read.value().faces;
  if (faces.empty())
    return Error{"mesh " + path + " has no triangles"};
  for (size_t f = 0; f < faces.size(); ++f)
    if (faces[f].minCoeff() < 0 || faces[f].maxCoeff() >= static_cast<int>(vertices.size()))
      return Error{"mesh " + path + ": face " + std::to_string(f + 1) +
                   " names a vertex it does not have"};
  if (const std::string bad = nonFiniteVertex(vertices); !bad.empty())
    return Error{"mesh " + path + ": " + bad + " is not a finite number; fix or remove it"};
  TriangleMesh& mesh = out.mesh;
  mesh.V.resize(static_cast<Eigen::Index>(vertices.size()), 3);
  for (size_t i = 0; i < vertices.size(); ++i)
    mesh.V.row(static_cast<Eigen::Index>(i)) = vertices[i];
  mesh.F.resize(static_cast<Eigen::Index>(faces.size()), 3);
  for (size_t i = 0; i < faces.size(); ++i)
    mesh.F.row(static_cast<Eigen::Index>(i)) = faces[i];
  return out;
}

}  // namespace defvol
