// The collision world against analytic distances: boxes, spheres, cylinders and meshes, touching,
// overlapping, inside a closed mesh, after pose and shape changes; and mesh files.

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "geometry/collision_world.h"
#include "geometry/mesh_import.h"
#include "tests/unit_cell_lattice.h"

namespace defvol {
namespace {

Lattice cube() {
  return unitCellLattice();
}

Eigen::Isometry3d at(double x, double y, double z) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() << x, y, z;
  return T;
}

// The closed surface of the box [−h, h]³: 8 vertices, 12 outward triangles.
TriangleMesh boxMesh(double h) {
  TriangleMesh m;
  m.V.resize(8, 3);
  for (int i = 0; i < 8; ++i)
    m.V.row(i) << (i & 1 ? h : -h), (i & 2 ? h : -h), (i & 4 ? h : -h);
  m.F.resize(12, 3);
  m.F << 0, 2, 1, 1, 2, 3, 4, 5, 6, 5, 7, 6, 0, 1, 4, 1, 5, 4, 2, 6, 3, 3, 6, 7, 0, 4, 2, 2, 4, 6,
      1, 3, 5, 3, 7, 5;
  return m;
}

// Bullet's GJK on these exact shapes, in double precision, is good to ~1e-9; 1e-6 is the
// issue's bar.
constexpr double kTol = 1e-6;

class Obstacles : public ::testing::TestWithParam<bool> {};  // box primitive or box mesh

TEST_P(Obstacles, DistanceTouchingOverlapAndPose) {
  const Lattice lattice = cube();
  CollisionWorld world;
  if (GetParam())
    world.addMesh(boxMesh(0.5), at(2, 0, 0));
  else
    world.addBox({0.5, 0.5, 0.5}, at(2, 0, 0));  // spans x ∈ [1.5, 2.5]
  world.setBody(lattice.cells(), lattice.rest());

  CollisionWorld::Placed placed =
      world.at(lattice.rest(), at(1.2, 0, 0));  // cell x ∈ [1.2, 1.3]: 0.2 m away
  EXPECT_NEAR(placed.clearance(1.0), 0.2, kTol);
  EXPECT_FALSE(placed.inCollision(0.0));
  EXPECT_FALSE(placed.inCollision(0.19));
  EXPECT_TRUE(placed.inCollision(0.21));
  EXPECT_NEAR(placed.clearance(0.1), 0.1, kTol);  // capped at max_distance

  placed = world.at(lattice.rest(), at(1.4, 0, 0));  // touching the face
  EXPECT_NEAR(placed.clearance(1.0), 0.0, kTol);
  EXPECT_TRUE(placed.inCollision(0.0));

  placed = world.at(lattice.rest(), at(1.45, 0, 0));  // 5 cm into the box
  EXPECT_NEAR(placed.clearance(1.0), -0.05, kTol);
  EXPECT_TRUE(placed.inCollision(0.0));

  // Turned 90° about z, beside the box along −y: the cell spans y ∈ [−0.9, −0.8], box y ≥ −0.5.
  Eigen::Isometry3d turned = at(2, -0.9, 0);
  turned.linear() = Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  placed = world.at(lattice.rest(), turned);
  EXPECT_NEAR(placed.clearance(1.0), 0.3, kTol);

  // A shape change: one corner pulled 0.25 m towards the box (+y) moves the nearest point.
  Positions X = lattice.rest();
  // In the lattice's frame +x maps to world +y under `turned`; move the four far-x corners 0.25 m.
  for (int m : {lattice.index(1, 0, 0), lattice.index(1, 1, 0), lattice.index(1, 0, 1),
                lattice.index(1, 1, 1)})
    X(m, 0) += 0.25;
  placed = world.at(X, turned);
  EXPECT_NEAR(placed.clearance(1.0), 0.05, kTol);
}

// Each query answers for its own placement: two placements asked in turn do not see each other
// (the world keeps no pose between queries).
TEST(CollisionWorld, PlacementsAskedInTurnAnswerForThemselves) {
  const Lattice lattice = cube();
  CollisionWorld world;
  world.addBox({0.5, 0.5, 0.5}, at(2, 0, 0));
  world.setBody(lattice.cells(), lattice.rest());
  CollisionWorld::Placed away = world.at(lattice.rest(), at(1.2, 0, 0));
  CollisionWorld::Placed inside = world.at(lattice.rest(), at(1.45, 0, 0));
  EXPECT_FALSE(away.inCollision(0.0));
  EXPECT_TRUE(inside.inCollision(0.0));
  EXPECT_NEAR(away.clearance(1.0), 0.2, kTol);
  EXPECT_NEAR(inside.clearance(1.0), -0.05, kTol);
  EXPECT_FALSE(away.inCollision(0.0));
}

INSTANTIATE_TEST_SUITE_P(CollisionWorld, Obstacles, ::testing::Values(false, true),
                         [](const ::testing::TestParamInfo<bool>& p) {
                           return std::string(p.param ? "mesh" : "box");
                         });

TEST(CollisionWorld, SphereAndCylinder) {
  const Lattice lattice = cube();
  {
    CollisionWorld world;
    world.addSphere(0.3, at(1, 0, 0));
    world.setBody(lattice.cells(), lattice.rest());
    // The cell's face x = 0.1 is 0.9 from the centre, straight on: clearance 0.6.
    EXPECT_NEAR(world.at(lattice.rest(), Eigen::Isometry3d::Identity()).clearance(2.0), 0.6, kTol);
  }
  {
    CollisionWorld world;
    world.addCylinder(0.2, 1.0, at(0, 1, 0));  // axis z through (0, 1): side at y = 0.8
    world.setBody(lattice.cells(), lattice.rest());
    EXPECT_NEAR(world.at(lattice.rest(), Eigen::Isometry3d::Identity()).clearance(2.0), 0.75, kTol);
  }
}

TEST(CollisionWorld, InsideAClosedMeshCollides) {
  const Lattice lattice = cube();
  CollisionWorld world;
  world.addMesh(boxMesh(2.0), at(0, 0, 0));
  world.setBody(lattice.cells(), lattice.rest());
  EXPECT_TRUE(world.at(lattice.rest(), Eigen::Isometry3d::Identity())
                  .inCollision(0.0));  // no triangle near, but enclosed
  EXPECT_LT(world.at(lattice.rest(), Eigen::Isometry3d::Identity()).clearance(0.5), 0.0);
  CollisionWorld::Placed placed = world.at(lattice.rest(), at(5, 0, 0));
  EXPECT_FALSE(placed.inCollision(0.0));
  EXPECT_NEAR(placed.clearance(10.0), 3.0, kTol);
}

// Inside a closed mesh near its face, a clearance that reaches the face is still an inside one:
// negative, as inCollision says (it was the distance to the face, and a motion certified by it
// broke the path's check). Outside near the face, the distance; both queries agree at any cap.
TEST(CollisionWorld, ClearanceAgreesWithInCollisionNearTheInsideOfAClosedMesh) {
  const Lattice lattice = cube();
  CollisionWorld world;
  world.addMesh(boxMesh(2.0), at(0, 0, 0));
  world.setBody(lattice.cells(), lattice.rest());
  const Eigen::Vector3d extent = lattice.rest().colwise().maxCoeff().transpose();
  for (const double cap : {0.06, 0.5, 10.0}) {
    SCOPED_TRACE("cap " + std::to_string(cap));
    CollisionWorld::Placed placed =
        world.at(lattice.rest(), at(2.0 - extent.x() - 0.05, 0, 0));  // 5 cm from +x inside
    EXPECT_TRUE(placed.inCollision(0.01));
    EXPECT_NEAR(placed.clearance(cap), -0.05, kTol);
    EXPECT_NEAR(placed.clearances(cap)[0], -0.05, kTol);
    placed = world.at(lattice.rest(), at(2.05, 0, 0));  // 5 cm from +x outside
    EXPECT_FALSE(placed.inCollision(0.01));
    EXPECT_NEAR(placed.clearance(cap), 0.05, kTol);
  }
}

// A point inside flat_slot's slot (free space) from which two rays of an earlier set grazed
// the slot's edge, both counting a crossing twice: it was "inside" the wall, and a plan failed
// its own check. Every ray's parity may fail near an edge; the majority of three must not.
TEST(CollisionWorld, APointInASlotNearItsEdgeIsNotInsideTheWall) {
  const Result<ImportedMesh> wall = loadMesh(std::string(ASSET_DIR) + "/slot_wall.obj");
  ASSERT_TRUE(wall.ok());
  CollisionWorld world;
  world.addMesh(wall.value().mesh, Eigen::Isometry3d::Identity());
  EXPECT_NEAR(world.pointClearance({0.033911, 0.089140, 0.018908}, 1.0), 0.0161, 1e-3);
}

TEST(CollisionWorld, PointClearance) {
  for (const bool mesh : {false, true}) {
    SCOPED_TRACE(mesh ? "box mesh" : "box primitive");
    CollisionWorld world;  // no lattice needed for point queries
    if (mesh)
      world.addMesh(boxMesh(0.5), at(1, 0, 0));
    else
      world.addBox({0.5, 0.5, 0.5}, at(1, 0, 0));
    EXPECT_NEAR(world.pointClearance({0, 0, 0}, 1.0), 0.5, kTol);                   // face x = 0.5
    EXPECT_NEAR(world.pointClearance({0, 0, 0}, 0.3), 0.3, kTol);                   // capped
    EXPECT_NEAR(world.pointClearance({2, 1, 0}, 2.0), std::hypot(0.5, 0.5), kTol);  // an edge
    EXPECT_NEAR(world.pointClearance({1, 0, 0.3}, 1.0), -0.2, kTol);  // inside, 0.2 from the top
    EXPECT_LT(world.pointClearance({1, 0, 0}, 0.1), 0.0);  // deep inside, nothing within reach
  }
}

TEST(CollisionWorld, OpenMeshHasNoInside) {
  TriangleMesh m = boxMesh(2.0);
  m.F.conservativeResize(10, 3);  // two triangles removed: open
  EXPECT_FALSE(isClosed(m));
  EXPECT_TRUE(isClosed(boxMesh(1.0)));
  const Lattice lattice = cube();
  CollisionWorld world;
  world.addMesh(m, at(0, 0, 0));
  world.setBody(lattice.cells(), lattice.rest());
  EXPECT_FALSE(world.at(lattice.rest(), Eigen::Isometry3d::Identity()).inCollision(0.0));
}

std::filesystem::path scratchFile(const std::string& name, const std::string& text) {
  const auto dir =
      std::filesystem::temp_directory_path() / ("defvol_mesh_" + std::to_string(getpid()));
  std::filesystem::create_directories(dir);
  std::ofstream(dir / name) << text;
  return dir / name;
}

TEST(MeshImport, ObjLoadsAsAClosedMesh) {
  std::string obj;
  const TriangleMesh box = boxMesh(0.5);
  for (int i = 0; i < 8; ++i)
    obj += "v " + std::to_string(box.V(i, 0)) + " " + std::to_string(box.V(i, 1)) + " " +
           std::to_string(box.V(i, 2)) + "\n";
  for (int f = 0; f < 12; ++f)
    obj += "f " + std::to_string(box.F(f, 0) + 1) + " " + std::to_string(box.F(f, 1) + 1) + " " +
           std::to_string(box.F(f, 2) + 1) + "\n";
  const auto mesh = loadMesh(scratchFile("box.obj", obj).string());
  ASSERT_TRUE(mesh.ok()) << mesh.error().message;
  EXPECT_EQ(mesh.value().mesh.F.rows(), 12);
  EXPECT_EQ(mesh.value().mesh.V.rows(), 8);
  EXPECT_TRUE(isClosed(mesh.value().mesh));
  EXPECT_NEAR(mesh.value().mesh.V.maxCoeff(), 0.5, 1e-12);
}

TEST(MeshImport, BadFilesAreErrors) {
  const auto missing = loadMesh("/nonexistent/frame.obj");
  ASSERT_FALSE(missing.ok());
  EXPECT_NE(missing.error().message.find("does not exist"), std::string::npos);

  const auto garbage =
      loadMesh(scratchFile("garbage.stl", "solid x\nthis is not a mesh\n").string());
  EXPECT_FALSE(garbage.ok());

  const auto points = loadMesh(scratchFile("points.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\n").string());
  ASSERT_FALSE(points.ok());
}

}  // namespace
}  // namespace defvol
