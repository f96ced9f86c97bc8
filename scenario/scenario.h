#pragma once
// A scenario as loaded from its YAML file (scenario_loader.h): plain, validated data in SI units
// and radians, with every mesh already read. Two kinds:
// - plan: an object moved from a start to a goal configuration among obstacles (paper §3);
// - shapes: a list of constraint sets whose minimum-energy shapes are shown (Fig. 3, Fig. 4).
// The file's own syntax (degrees, roll-pitch-yaw, relative paths) lives only in the loader.
#include <Eigen/Geometry>
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "body/fixed_masses.h"
#include "body/lattice.h"
#include "body/pipe_constraint.h"
#include "core/units.h"
#include "geometry/mesh_frame.h"
#include "geometry/mesh_import.h"
#include "geometry/triangle_mesh.h"
#include "planning/configuration.h"
#include "planning/planning_problem.h"
#include "solve/shape_checks.h"

namespace defvol {

/// Where something came from, for messages: "file:line:column" (both 1-based).
struct SourceLocation {
  std::string file;
  int line = 0;
  int column = 0;
  std::string str() const;
};

struct Obstacle {
  enum class Kind { kMesh, kBox, kSphere, kCylinder };
  Kind kind = Kind::kBox;
  std::string name;
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();  ///< in the world
  // kMesh
  std::string mesh_path;  ///< as resolved (relative to the scenario file)
  TriangleMesh mesh;      ///< in defvol's frame (+Z up, metres, as loadMesh turns it), before
                          ///< scale
  MeshFrame mesh_frame;   ///< the frame the file stated, and what loadMesh did to it
  Eigen::Vector3d scale = Eigen::Vector3d::Ones();
  // kBox: full size; kSphere, kCylinder: radius; kCylinder: height along the pose's z
  Eigen::Vector3d size = Eigen::Vector3d::Zero();
  double radius = 0.0;
  double height = 0.0;
  // Looks (rendering only): sRGB 0–1 (none: the renderer's default), and opacity in (0, 1].
  std::optional<Eigen::Vector3d> colour;
  double opacity = 1.0;
  SourceLocation where;
};

struct Camera {
  Eigen::Vector3d eye = Eigen::Vector3d::Zero();
  Eigen::Vector3d target = Eigen::Vector3d::Zero();
  Eigen::Vector3d up = Eigen::Vector3d::UnitZ();
  double fov = 40.0 * kDegree;  ///< vertical [rad]
};

struct RenderOptions {
  int width = 1280, height = 720;
  std::optional<Camera> camera;  ///< none: framed on the scene's bounds
  int frames = 120;
  int snapshots = 6;
  enum class SnapshotStyle { kOverlay, kPanels };
  SnapshotStyle snapshot_style = SnapshotStyle::kOverlay;
  bool strain_colours = false;
};

/// One constraint set of a shapes scenario, already turned into fixed masses.
struct ShapeCase {
  std::string name;
  FixedMasses fixed;
  /// Set when the case is a pipe constraint (the Hermite guess then starts the solve).
  std::optional<PipeConstraint> pipe;
  SourceLocation where;
};

/// How much a scenario may ask for before it is refused (key `caps`; the masses' cap is the
/// object's, LatticeSettings::max_masses). Each default guards against minutes of silence or
/// gigabytes of memory: 100 001 boxes or a 2-million-triangle floor gave no answer in minutes.
/// A scenario that needs more raises them.
struct ResourceCaps {
  long obstacles = 10000;
  long triangles = 1'000'000;                        ///< over all the meshes
  std::uintmax_t mesh_bytes = kDefaultMaxMeshBytes;  ///< per mesh file
};

struct Scenario {
  enum class Kind { kPlan, kShapes };
  Kind kind = Kind::kPlan;
  std::string path;  ///< the scenario file
  std::string name;  ///< the file's stem unless given
  /// The object, its limits and margin, the anchor; for kPlan also the start, goal and bounds.
  PlanningProblem problem;
  std::vector<Obstacle> obstacles;
  ResourceCaps caps;
  // kPlan
  SourceLocation start_where, goal_where;
  PlannerSettings planner;
  // kShapes
  std::vector<ShapeCase> shapes;
  RenderOptions render;

  bool anchored() const { return problem.anchored(); }
};

}  // namespace defvol
