// The glTF export (output/gltf_export.h, gltf_scene.h) read back with tinygltf: +Y up positions
// and normals, one node and mesh per frame shown at k / fps by a STEP scale channel, sRGB turned
// linear, see-through obstacles blended from both sides, the same bytes twice, bad input refused
// with no file.
#include <gtest/gtest.h>
#include <tiny_gltf.h>
#include <unistd.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "geometry/mesh_import.h"
#include "load_scenario_or_abort.h"
#include "output/gltf_export.h"
#include "output/gltf_scene.h"
#include "output/render_scene.h"
#include "render/colour_map.h"
#include "render/lattice_surface.h"
#include "solve/shape_checks.h"

namespace {

using namespace defvol;

namespace fs = std::filesystem;

struct Fixture {
  Scenario sc = loadOrAbort(std::string(SCENARIO_DIR) + "/small_post.yaml");
  Lattice lattice = Lattice::create(sc.problem.object).value();
  /// Frame 0 at rest; frame 1 lifted 0.2 m along the world's +Z; frame 2 stretched 10 % along x.
  std::vector<Positions> frames() const {
    Positions lifted = lattice.rest();
    lifted.col(2).array() += 0.2;
    Positions stretched = lattice.rest();
    stretched.col(0) *= 1.1;
    return {lattice.rest(), lifted, stretched};
  }
};

tinygltf::Model readBack(const std::string& bytes) {
  tinygltf::TinyGLTF loader;
  tinygltf::Model m;
  std::string err, warn;
  const bool ok = loader.LoadBinaryFromMemory(&m, &err, &warn,
                                              reinterpret_cast<const unsigned char*>(bytes.data()),
                                              static_cast<unsigned>(bytes.size()));
  EXPECT_TRUE(ok) << err;
  EXPECT_EQ(err, "");
  EXPECT_EQ(warn, "");
  return m;
}

/// An accessor's floats, `width` per element.
std::vector<float> floats(const tinygltf::Model& m, int accessor) {
  const tinygltf::Accessor& a = m.accessors[size_t(accessor)];
  EXPECT_EQ(a.componentType, TINYGLTF_COMPONENT_TYPE_FLOAT);
  const int width = tinygltf::GetNumComponentsInType(uint32_t(a.type));
  const tinygltf::BufferView& v = m.bufferViews[size_t(a.bufferView)];
  const unsigned char* p = m.buffers[size_t(v.buffer)].data.data() + v.byteOffset + a.byteOffset;
  std::vector<float> out(a.count * size_t(width));
  std::memcpy(out.data(), p, out.size() * sizeof(float));
  return out;
}

const tinygltf::Node& node(const tinygltf::Model& m, const std::string& name) {
  for (const tinygltf::Node& n : m.nodes)
    if (n.name == name)
      return n;
  ADD_FAILURE() << "no node " << name;
  return m.nodes.front();
}

std::string frameNode(size_t k) {
  char name[48];
  std::snprintf(name, sizeof name, "lattice frame %04zu", k);
  return name;
}

float linear(float srgb) {
  return srgb <= 0.04045f ? srgb / 12.92f : std::pow((srgb + 0.055f) / 1.055f, 2.4f);
}

TEST(GltfExport, PositionsAndNormalsAreTurnedToYUpFramePerFrame) {
  const Fixture f;
  const std::vector<Positions> frames = f.frames();
  const GltfScene scene = pathGltfScene(f.sc, f.lattice, frames, 0.0, 30.0);
  const Result<std::string> bytes = glbBytes(scene);
  ASSERT_TRUE(bytes.ok()) << bytes.error().message;
  const tinygltf::Model m = readBack(bytes.value());
  ASSERT_EQ(m.meshes.size(), f.sc.obstacles.size() + frames.size());
  const render::LatticeSurface surface = render::latticeSurface(bodyGrid(f.lattice));
  for (size_t k = 0; k < frames.size(); ++k) {
    const std::string name = frameNode(k);
    const tinygltf::Primitive& p = m.meshes[size_t(node(m, name).mesh)].primitives.at(0);
    const std::vector<float> P = floats(m, p.attributes.at("POSITION"));
    ASSERT_EQ(P.size(), 3 * surface.mass.size());
    for (size_t i = 0; i < surface.mass.size(); ++i) {
      const Eigen::Vector3f x = frames[k].row(surface.mass[i]).cast<float>();
      // (x, y, z) -> (x, z, -y): a copy of floats, so exact.
      EXPECT_EQ(P[3 * i + 0], x.x());
      EXPECT_EQ(P[3 * i + 1], x.z());
      EXPECT_EQ(P[3 * i + 2], -x.y());
    }
    EXPECT_EQ(p.attributes.count("COLOR_0"), 0u) << "no strain colours asked for";
  }
  // Frame 1 is frame 0 lifted along the world's +Z: in glTF that is +Y.
  const auto pos = [&](const char* n) {
    return floats(m, m.meshes[size_t(node(m, n).mesh)].primitives[0].attributes.at("POSITION"));
  };
  const std::vector<float> a = pos("lattice frame 0000"), b = pos("lattice frame 0001");
  EXPECT_NEAR(b[1] - a[1], 0.2f, 1e-6f);  // float rounding of 0.2 + a coordinate
  EXPECT_EQ(b[0], a[0]);
  EXPECT_EQ(b[2], a[2]);
  // Normals are unit and the world's top side (+Z outward) points along glTF's +Y.
  const tinygltf::Primitive& p0 =
      m.meshes[size_t(node(m, "lattice frame 0000").mesh)].primitives[0];
  const std::vector<float> N = floats(m, p0.attributes.at("NORMAL"));
  Eigen::MatrixX3f V, Nz;
  render::surfaceGeometry(surface, frames[0], V, Nz);
  int up = 0;
  for (size_t i = 0; i < surface.mass.size(); ++i) {
    const Eigen::Vector3f n(N[3 * i], N[3 * i + 1], N[3 * i + 2]);
    EXPECT_NEAR(n.norm(), 1.0f, 1e-6f);
    if (Nz(Eigen::Index(i), 2) > 0.99f) {
      EXPECT_GT(n.y(), 0.99f);
      ++up;
    }
  }
  EXPECT_GT(up, 0);
}

TEST(GltfExport, EachFrameIsShownFromKOverFpsByAStepScaleChannel) {
  const Fixture f;
  const double fps = 30.0;
  const GltfScene scene = pathGltfScene(f.sc, f.lattice, f.frames(), 0.0, fps);
  const tinygltf::Model m = readBack(glbBytes(scene).value());
  ASSERT_EQ(m.animations.size(), 1u);
  const tinygltf::Animation& anim = m.animations[0];
  ASSERT_EQ(anim.channels.size(), 3u);
  for (size_t k = 0; k < 3; ++k) {
    const tinygltf::AnimationChannel& c = anim.channels[k];
    EXPECT_EQ(c.target_path, "scale");
    const std::string name = frameNode(k);
    EXPECT_EQ(m.nodes[size_t(c.target_node)].name, name);
    const tinygltf::AnimationSampler& s = anim.samplers[size_t(c.sampler)];
    EXPECT_EQ(s.interpolation, "STEP");
    const std::vector<float> t = floats(m, s.input), v = floats(m, s.output);
    ASSERT_EQ(v.size(), 3 * t.size());
    EXPECT_EQ(t.front(), 0.0f) << "every channel covers the time line from 0";
    // Visible (scale 1) exactly on [k / fps, (k + 1) / fps); the last frame holds to the end.
    for (size_t i = 0; i < t.size(); ++i) {
      const bool shown = t[i] >= float(k / fps) && (t[i] < float((k + 1) / fps) || k == 2);
      EXPECT_EQ(v[3 * i], shown ? 1.0f : 0.0f) << "frame " << k << " at t = " << t[i];
    }
    EXPECT_FLOAT_EQ(t.back(), float((k + 1) / fps));
  }
  // Without playback, frame 0 shows and the others are hidden.
  EXPECT_EQ(node(m, "lattice frame 0000").scale, (std::vector<double>{1, 1, 1}));
  EXPECT_EQ(node(m, "lattice frame 0002").scale, (std::vector<double>{0, 0, 0}));
  EXPECT_EQ(anim.extras.Get("frames").Get<int>(), 3);
}

TEST(GltfExport, StrainColoursBecomeLinearVertexColours) {
  const Fixture f;
  const std::vector<Positions> frames = f.frames();
  const double range = f.sc.problem.limits.strain;
  const tinygltf::Model m =
      readBack(glbBytes(pathGltfScene(f.sc, f.lattice, frames, range, 30.0)).value());
  const render::LatticeSurface surface = render::latticeSurface(bodyGrid(f.lattice));
  for (size_t k : {size_t(0), size_t(2)}) {
    const std::string name = frameNode(k);
    const tinygltf::Primitive& p = m.meshes[size_t(node(m, name).mesh)].primitives[0];
    const std::vector<float> C = floats(m, p.attributes.at("COLOR_0"));
    const Eigen::VectorXd e = massStrain(f.lattice, frames[k]);
    for (size_t i = 0; i < surface.mass.size(); ++i) {
      const Eigen::Vector3f srgb = render::strainColour(e[surface.mass[i]], range);
      for (int c = 0; c < 3; ++c)
        EXPECT_NEAR(C[3 * i + size_t(c)], linear(srgb[c]), 1e-6f);
    }
    if (k == 0) {  // at rest: the map's neutral grey, 221/255 sRGB
      EXPECT_NEAR(C[0], linear(221.0f / 255.0f), 1e-6f);
      EXPECT_NEAR(C[0], C[2], 1e-6f);
    } else {  // stretched 10 %: red over blue
      EXPECT_GT(C[0], C[2] + 0.1f);
    }
  }
  // The lattice's material is white, so the vertex colours are the colours seen.
  const tinygltf::Material& lattice = m.materials[size_t(
      m.meshes[size_t(node(m, "lattice frame 0000").mesh)].primitives[0].material)];
  EXPECT_EQ(lattice.pbrMetallicRoughness.baseColorFactor, (std::vector<double>{1, 1, 1, 1}));
}

GltfScene boxScene(float opacity) {
  GltfScene s;
  GltfObstacle box;
  box.name = "box";
  box.mesh = render::boxMesh(Eigen::Vector3d(1, 2, 3), Eigen::Isometry3d::Identity());
  box.colour = Eigen::Vector3f(0.5f, 0.25f, 1.0f);
  box.opacity = opacity;
  s.obstacles.push_back(box);
  const render::SceneMesh lattice =
      render::boxMesh(Eigen::Vector3d(0.1, 0.1, 0.1), Eigen::Isometry3d::Identity());
  s.surface.F = lattice.F;
  s.surface.V = {lattice.V};
  s.surface.N = {lattice.N};
  return s;
}

TEST(GltfExport, ObstacleMaterialsCarryColourAndOpacity) {
  for (const float opacity : {1.0f, 0.4f}) {
    const tinygltf::Model m = readBack(glbBytes(boxScene(opacity)).value());
    const tinygltf::Node& n = node(m, "box");
    const tinygltf::Material& mat =
        m.materials[size_t(m.meshes[size_t(n.mesh)].primitives[0].material)];
    const std::vector<double>& c = mat.pbrMetallicRoughness.baseColorFactor;
    ASSERT_EQ(c.size(), 4u);
    EXPECT_NEAR(c[0], linear(0.5f), 1e-6);  // 0.214
    EXPECT_NEAR(c[1], linear(0.25f), 1e-6);
    EXPECT_NEAR(c[2], 1.0, 1e-6);
    EXPECT_NEAR(c[3], opacity, 1e-7);
    EXPECT_EQ(mat.alphaMode, opacity < 1.0f ? "BLEND" : "OPAQUE");
    EXPECT_EQ(mat.doubleSided, opacity < 1.0f);
    EXPECT_EQ(mat.pbrMetallicRoughness.metallicFactor, 0.0);
    // The box's 3 m along the world's z is glTF's y; its 2 m along y is glTF's z.
    const tinygltf::Accessor& a =
        m.accessors[size_t(m.meshes[size_t(n.mesh)].primitives[0].attributes.at("POSITION"))];
    EXPECT_EQ(a.maxValues, (std::vector<double>{0.5, 1.5, 1.0}));
    EXPECT_EQ(a.minValues, (std::vector<double>{-0.5, -1.5, -1.0}));
  }
}

// A second reader, assimp (which defvol's mesh loader turns from glTF's +Y up to +Z up), finds
// the scene where defvol put it, and outward: the signed volume of the two closed boxes is the
// sum of theirs (a mirrored axis or a flipped winding would negate it).
TEST(GltfExport, AssimpReadsTheFileBackInDefvolsFrame) {
  GltfScene s = boxScene(1.0f);
  const Eigen::Isometry3d at(Eigen::Translation3d(1.0, 2.0, 3.0));
  s.obstacles[0].mesh = render::boxMesh(Eigen::Vector3d(1, 2, 3), at);
  const fs::path file =
      fs::temp_directory_path() / ("defvol_gltf_" + std::to_string(getpid()) + "_assimp.glb");
  ASSERT_TRUE(writeGlb(s, file.string()).ok());
  const Result<ImportedMesh> m = loadMesh(file.string());
  fs::remove(file);
  ASSERT_TRUE(m.ok()) << m.error().message;
  EXPECT_EQ(m.value().frame.format, "glTF");
  const TriangleMesh& t = m.value().mesh;
  ASSERT_EQ(t.F.rows(), 24) << "two boxes of 12 triangles (frame 0 and the obstacle)";
  const Eigen::AlignedBox3d box(t.V.colwise().minCoeff().transpose(),
                                t.V.colwise().maxCoeff().transpose());
  // The union of the lattice's 0.1 m cube at the origin and the 1 x 2 x 3 box at (1, 2, 3).
  EXPECT_TRUE(box.min().isApprox(Eigen::Vector3d(-0.05, -0.05, -0.05), 1e-6)) << box.min();
  EXPECT_TRUE(box.max().isApprox(Eigen::Vector3d(1.5, 3.0, 4.5), 1e-6)) << box.max();
  double volume = 0.0;
  for (Eigen::Index f = 0; f < t.F.rows(); ++f)
    volume += t.V.row(t.F(f, 0)).dot(t.V.row(t.F(f, 1)).cross(t.V.row(t.F(f, 2)))) / 6.0;
  EXPECT_NEAR(volume, 6.0 + 0.001, 1e-5);
}

TEST(GltfExport, TheSameSceneGivesTheSameBytes) {
  const Fixture f;
  const GltfScene scene = pathGltfScene(f.sc, f.lattice, f.frames(), 0.2, 30.0);
  const std::string a = glbBytes(scene).value();
  EXPECT_EQ(a, glbBytes(pathGltfScene(f.sc, f.lattice, f.frames(), 0.2, 30.0)).value());
  EXPECT_EQ(a.substr(0, 4), "glTF");
}

TEST(GltfExport, BadInputIsRefusedWithNoFile) {
  const fs::path dir = fs::temp_directory_path() / ("defvol_gltf_" + std::to_string(getpid()));
  fs::create_directories(dir);
  GltfScene empty = boxScene(1.0f);
  empty.surface.V.clear();
  empty.surface.N.clear();
  GltfScene nan = boxScene(1.0f);
  nan.surface.V[0](3, 1) = std::nanf("");
  GltfScene bad_index = boxScene(1.0f);
  bad_index.obstacles[0].mesh.F(0, 0) = 1000;
  GltfScene no_fps = boxScene(1.0f);
  no_fps.fps = 0.0;
  for (const auto& [scene, says] : std::vector<std::pair<GltfScene, std::string>>{
           {empty, "no frames to export"},
           {nan, "lattice frame 0 has a non-finite vertex position"},
           {bad_index, "obstacle 1 (box) has a triangle index outside its"},
           {no_fps, "frames per second must be a positive number"}}) {
    const fs::path file = dir / "bad.glb";
    const Status s = writeGlb(scene, file.string());
    ASSERT_FALSE(s.ok()) << says;
    EXPECT_NE(s.error().message.find(says), std::string::npos) << s.error().message;
    EXPECT_NE(s.error().message.find(file.string()), std::string::npos) << "names the file";
    EXPECT_FALSE(fs::exists(file)) << says;
  }
  // A target that cannot be written: named with the system's reason, nothing left behind.
  std::ofstream(dir / "a_file") << "x";
  const Status s = writeGlb(boxScene(1.0f), (dir / "a_file" / "out.glb").string());
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.error().message.find("a_file"), std::string::npos) << s.error().message;
  EXPECT_FALSE(fs::exists(dir / "a_file" / "out.glb"));
  ASSERT_TRUE(writeGlb(boxScene(1.0f), (dir / "ok.glb").string()).ok());
  EXPECT_EQ(fs::file_size(dir / "ok.glb"), glbBytes(boxScene(1.0f)).value().size());
  fs::remove_all(dir);
}

}  // namespace
