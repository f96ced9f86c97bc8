// loadMesh brings a mesh file into defvol's frame (+Z up, metres) as the file states it:
// COLLADA's <up_axis> and <unit>, glTF's +Y up by its spec, and nothing for OBJ. Each data file
// is one triangle written with the file coordinates (1 2 3) (4 5 6) (7 8 10).

#include <gtest/gtest.h>

#include <string>

#include "geometry/mesh_import.h"

namespace defvol {
namespace {

std::string meshFile(const std::string& name) {
  return std::string(TEST_DATA_DIR) + "/meshes/" + name;
}

/// The loaded vertices, exactly: every turn is a signed permutation of the axes.
void expectVertices(const TriangleMesh& mesh, const Eigen::Matrix3d& expected) {
  ASSERT_EQ(mesh.V.rows(), 3);
  ASSERT_EQ(mesh.F.rows(), 1);
  for (int i = 0; i < 3; ++i)
    for (int k = 0; k < 3; ++k)
      EXPECT_EQ(mesh.V(i, k), expected(i, k)) << "vertex " << i << ", coordinate " << k;
}

ImportedMesh loadFrom(const std::string& path) {
  const Result<ImportedMesh> m = loadMesh(path);
  EXPECT_TRUE(m.ok()) << (m.ok() ? "" : m.error().message);
  return m.ok() ? m.value() : ImportedMesh{};
}

ImportedMesh load(const std::string& name) {
  return loadFrom(meshFile(name));
}

TEST(MeshFrames, ColladaZUpIsTakenAsWritten) {
  const ImportedMesh m = load("triangle_z_up.dae");
  Eigen::Matrix3d v;
  v << 1, 2, 3, 4, 5, 6, 7, 8, 10;
  expectVertices(m.mesh, v);
  EXPECT_EQ(m.frame.format, "COLLADA");
  EXPECT_EQ(m.frame.up, UpAxis::kZ);
  EXPECT_FALSE(m.frame.up_by_default);
  EXPECT_EQ(m.frame.unit, 1.0);
  EXPECT_FALSE(m.frame.unit_stated);
  // Silent on its unit: metres is the spec's default, an assumption the line must not hide.
  EXPECT_EQ(describe(m.frame), "COLLADA, Z_UP, no unit (taken as metres)");
}

TEST(MeshFrames, ColladaStatingZUpAndMetresIsAsRead) {
  const ImportedMesh m = load("triangle_z_up_m.dae");
  Eigen::Matrix3d v;
  v << 1, 2, 3, 4, 5, 6, 7, 8, 10;
  expectVertices(m.mesh, v);
  EXPECT_TRUE(m.frame.unit_stated);
  EXPECT_EQ(describe(m.frame), "COLLADA, Z_UP, unit 1 m (as read)");
}

TEST(MeshFrames, ColladaYUpIsTurnedSoThatYBecomesZ) {
  // +90 degrees about x: (x, y, z) -> (x, -z, y).
  const ImportedMesh m = load("triangle_y_up.dae");
  Eigen::Matrix3d v;
  v << 1, -3, 2, 4, -6, 5, 7, -10, 8;
  expectVertices(m.mesh, v);
  EXPECT_EQ(m.frame.up, UpAxis::kY);
  EXPECT_EQ(describe(m.frame), "COLLADA, Y_UP turned to Z up, no unit (taken as metres)");
}

TEST(MeshFrames, ColladaWithoutUpAxisIsYUpByTheSpec) {
  const ImportedMesh m = load("triangle_no_up_axis.dae");
  Eigen::Matrix3d v;
  v << 1, -3, 2, 4, -6, 5, 7, -10, 8;
  expectVertices(m.mesh, v);
  EXPECT_EQ(m.frame.up, UpAxis::kY);
  EXPECT_TRUE(m.frame.up_by_default);
}

TEST(MeshFrames, ColladaXUpIsTurnedSoThatXBecomesZ) {
  // COLLADA's X_UP has right -Y, up +X, in +Z; Z_UP has right +X, up +Z, in -Y:
  // (x, y, z) -> (-y, -z, x), a proper rotation.
  const ImportedMesh m = load("triangle_x_up.dae");
  Eigen::Matrix3d v;
  v << -2, -3, 1, -5, -6, 4, -8, -10, 7;
  expectVertices(m.mesh, v);
  EXPECT_EQ(m.frame.up, UpAxis::kX);
}

TEST(MeshFrames, ColladaUnitIsScaledToMetres) {
  const ImportedMesh m = load("triangle_z_up_cm.dae");
  // assimp scales in single precision: each coordinate is the float product 0.01f * c.
  const auto cm = [](float c) { return static_cast<double>(0.01f * c); };
  Eigen::Matrix3d v;
  v << cm(1), cm(2), cm(3), cm(4), cm(5), cm(6), cm(7), cm(8), cm(10);
  expectVertices(m.mesh, v);
  EXPECT_EQ(m.frame.unit, 0.01);
  EXPECT_TRUE(m.frame.unit_stated);
  EXPECT_EQ(describe(m.frame), "COLLADA, Z_UP, unit 0.01 m → scaled to metres");
}

TEST(MeshFrames, GltfIsYUpByItsSpec) {
  const ImportedMesh m = load("triangle.gltf");
  Eigen::Matrix3d v;
  v << 1, -3, 2, 4, -6, 5, 7, -10, 8;
  expectVertices(m.mesh, v);
  EXPECT_EQ(m.frame.format, "glTF");
  EXPECT_EQ(describe(m.frame),
            "glTF, +Y up (the glTF spec) turned to Z up, metres (the glTF spec)");
}

TEST(MeshFrames, ObjStatesNoFrameAndIsTakenAsIs) {
  const ImportedMesh m = loadFrom(std::string(ASSET_DIR) + "/window_frame.stl");
  EXPECT_EQ(m.frame.format, "STL");
  EXPECT_EQ(m.frame.up, UpAxis::kUnstated);
  EXPECT_EQ(describe(m.frame), "STL, no frame in the file: taken as is (Z up, metres)");
}

TEST(MeshFrames, AnUnknownUpAxisIsAnError) {
  const std::string dir = ::testing::TempDir();
  const std::string path = dir + "/defvol_bad_up_axis.dae";
  {
    std::FILE* f = std::fopen(path.c_str(), "w");
    ASSERT_NE(f, nullptr);
    std::fputs("<COLLADA><asset><up_axis>W_UP</up_axis></asset></COLLADA>\n", f);
    std::fclose(f);
  }
  const Result<ImportedMesh> m = loadMesh(path);
  ASSERT_FALSE(m.ok());
  EXPECT_NE(m.error().message.find("expected X_UP, Y_UP or Z_UP"), std::string::npos)
      << m.error().message;
}

// Real meshes hold faces of zero area (OMPL.app's cubicles 16, its Twistycool 2): counted for
// `check`, not refused. Collinear corners count, however long the edges; a thin sliver does not.
TEST(MeshFaces, ZeroAreaFacesAreCounted) {
  TriangleMesh m;
  m.V.resize(5, 3);
  m.V << 0, 0, 0, 1, 0, 0, 2, 0, 0, 0, 1, 0, 1e3, 1e-6, 0;
  m.F.resize(3, 3);
  m.F << 0, 1, 2, 0, 1, 3, 0, 2, 4;
  EXPECT_EQ(zeroAreaFaces(m), 1);
}

}  // namespace
}  // namespace defvol
