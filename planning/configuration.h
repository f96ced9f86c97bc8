#pragma once
// What the planner plans over (docs/model.md "Configurations"): a configuration is the pipe
// constraint and the pose of face A's frame in the world. An anchored object keeps its pose and
// plans in the 5-D constraint space; a free one plans in SE(3) x constraint (11-D).
#include <Eigen/Geometry>
#include <array>
#include <cstdint>

#include "body/pipe_constraint.h"
#include "solve/shape_solver.h"

namespace defvol {

struct Configuration {
  PipeConstraint constraint;
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();  ///< face A's frame in the world
};

/// Where the planner samples. Angles in radians. A free object's orientation is unbounded.
struct Bounds {
  std::array<double, 5> constraint_min{};  ///< x, y, z [m], θ, φ [rad]
  std::array<double, 5> constraint_max{};
  Eigen::Vector3d position_min = Eigen::Vector3d::Zero();  ///< of face A's origin (free objects)
  Eigen::Vector3d position_max = Eigen::Vector3d::Zero();

  /// θ's range is a whole turn: θ is then an angle on a circle, not a coordinate. Motions turn
  /// it the short way round, through ±180° where that is shorter, and any θ is inside (B's axis
  /// at 184° is the one at −176°). Under a narrower range θ stays a coordinate, so that a motion
  /// between two states inside it stays inside it.
  bool circularTheta() const;
  bool contains(const PipeConstraint& c) const;
  bool contains(const Eigen::Vector3d& position) const;
  /// The nearest constraint inside (θ as it is on a circle).
  PipeConstraint clamp(const PipeConstraint& c) const;
};

/// The change of θ from `from` to `to` [rad]: to − from, or on a circle (Bounds::circularTheta)
/// the remainder of it in [−π, π], the short way round.
double thetaChange(double from, double to, bool circular);

/// The search over configurations (planner_algorithms.h).
enum class PlannerAlgorithm { kPRM, kLazyPRM, kRRTConnect, kKPIECE, kBiEST, kBITstar };

/// The planner's knobs, named as in the paper (§3), and the switches that turn our additions off
/// (the benchmark compares against the paper's unmodified scheme).
/// The finest step bound a scenario may ask for, in lattice spacings: a hundredth of a spacing
/// already means thousands of steps per edge; finer, an edge would never finish.
constexpr double kMinResolution = 0.01;

/// The one rule for seeds, wherever they come from: the command line, a scenario's or a sweep
/// manifest's YAML, Python's plan(), and every seed a benchmark derives (first + run). OMPL
/// rejects seed 0; 2^62 keeps a seed plus a run count inside a signed 64-bit integer and exact
/// in every JSON reader that reads integers as such.
constexpr std::uint64_t kMaxSeed = std::uint64_t{1} << 62;
/// The rule in words, for every message that refuses a seed.
constexpr const char* kSeedRule = "a whole number from 1 to 4611686018427387904 (2^62)";
constexpr bool validSeed(std::uint64_t seed) {
  return seed >= 1 && seed <= kMaxSeed;
}
/// The time limits [s] the command line and Python's plan() accept.
constexpr double kMaxTimeLimit = 1e7;

struct PlannerSettings {
  PlannerAlgorithm algorithm = PlannerAlgorithm::kPRM;
  /// Tree planners: the largest extension per step, as a fraction of the pipe's length (the
  /// state-space distance is about metres of mass motion).
  double range = 0.25;
  int nodes_per_deformation = 20;  ///< N: rigid placements tried per valid deformation
  int neighbours = 5;              ///< K: nearest neighbours a new node is connected to
  /// PRM: also connect a new node to this many nearest nodes of the same shape (rigid motions,
  /// collision checks only; quasi_static_prm.h), and bounce a free object rigidly in the
  /// enhancement. 0: the paper's K nearest only, and bounces towards random shapes.
  int rigid_neighbours = 10;
  /// PRM: also try edges between nodes already connected (the paper's PRM does; they add
  /// cycles, not connectivity, and smoothing shortens the path anyway).
  bool connect_within_components = false;
  /// PRM: the K nearest are tried only within this state-space distance, as a multiple of the
  /// pipe's length (0: any distance; rigid edges to the same shape are not limited).
  double max_deforming_edge = 0.0;
  /// M: extra nodes in difficult regions (OMPL's expandRoadmap) after every round of 10
  /// sampled milestones.
  int enhancement_nodes = 10;
  /// PRM: when the start's or the goal's component holds under a twentieth of a roadmap of at
  /// least 100 milestones, also grow that component by M milestones a round, RRT-Connect style
  /// (QuasiStaticPRM::extendComponent): an end boxed into a pocket is otherwise left behind
  /// while the roadmap fills the rest of the space.
  bool extend_query_ends = true;
  std::uint64_t seed = 1;
  double time_limit = 60.0;  ///< [s]
  /// Local-planner step bound: between consecutive states no mass moves more than
  /// resolution × the lattice's smallest spacing across its section (stepBound()), with
  /// resolution in [kMinResolution, 1].
  double resolution = 0.25;
  /// Free objects: the fraction of placements drawn by the bridge test, the rest uniform.
  double bridge_fraction = 0.5;
  /// Free objects: the fraction of deformations laid along the workspace corridor from start
  /// to goal (corridor/) instead of drawn uniformly; 0 turns the corridor off.
  double corridor_fraction = 0.5;
  /// The fraction of deformations drawn at the ends: for a free object the start's or the
  /// goal's own shape re-placed, for an anchored one a constraint near the start's or the goal's
  /// (deformation_sampler.h); corridor_fraction + end_shape_fraction ≤ 1.
  double end_shape_fraction = 0.2;
  /// Corridors searched: each the next-best route avoiding the ones before (at most).
  int corridors = 3;
  /// Passages per round of the roadmap, added as chains of milestones: for free objects with a
  /// corridor, tracks and bent equilibria moved rigidly through a narrow point of a route
  /// (passages/passage_sampler.h); for anchored ones, rows along face B's threading route
  /// (passages/threading_sampler.h). 0 turns them off.
  int passages = 1;
  /// Anchored objects: lay deformations along a corridor for face B as well.
  bool face_b_corridor = true;
  /// Laying along a corridor: half the samples where it squeezes, noise scaled by the room
  /// there, a few placements near the laid pose. Off: uniform along it, the fixed noise of 5 %
  /// of the length and 10°, one placement (the planner before the suite).
  bool narrow_laying = true;
  /// Edges between two nodes: before any minimization, probe the blend of the two end shapes
  /// at seven points along the motion, and reject the edge if one overlaps an obstacle
  /// (local_planner.h). Off: every edge is decided by its continuation alone.
  bool blend_probe = true;
  /// Rigid motions (edges that keep the shape) by conservative advancement: each pose checked
  /// measures its clearance, which certifies the motion onwards as far as it exceeds the margin
  /// (local_planner.h). Off: every pose a step bound apart is checked.
  bool conservative_advancement = true;

  /// Threads checking the PRM's edges (1: the calling thread only). The roadmap, the path and
  /// path.json are the same for any number; only the time is not.
  int threads = 1;

  SolverKind solver = SolverKind::kNewton;
  bool warm_start = true;  ///< continuation from the previous step's shape (else the guess)
  bool cache = true;       ///< the deformation cache (else every lookup minimizes again)

  /// Every number within the range the planner works in (the `planner:` reader's ranges): the
  /// first that is not, named, with its range. plan() asks it of its caller.
  Status validate() const;
};

}  // namespace defvol

namespace defvol {

/// The largest mass motion allowed between consecutive states of a motion [m]: resolution × the
/// smallest spacing across the section (y, z). Not along the length: refining a cable or a pipe
/// along its length (for its bending) keeps the bound, and with it the planner's steps and the
/// path's clearance guarantee (the scenes with coarse lattices have their section spacing as the
/// smallest, so their bound is the same either way).
///   spacing  lx, ly, lz [m]
double stepBound(const std::array<double, 3>& spacing, double resolution);

/// Equal up to the round-off of interpolating to t = 1 and of a pose kept as a quaternion
/// (1e-9 per coordinate, radian or metre): a path's last state and the goal it reaches.
bool nearlySame(const PipeConstraint& a, const PipeConstraint& b);
bool nearlySame(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b);
/// Exactly equal: a motion between them is rigid.
bool sameConstraint(const PipeConstraint& p, const PipeConstraint& q);

/// The configuration a fraction t of the way from a to b: the constraint linearly (θ by
/// thetaChange: the short way round when circular_theta, as the planner's motions take it under
/// a whole turn's bounds); and a face's pose, its translation linearly and its rotation along the
/// shortest arc (slerp), the other face placed by the constraint: face B's where the constraint
/// changes and face B moves under a quarter of what face A does, else face A's. At t = 0 and 1
/// exactly a's and b's pose.
Configuration interpolate(const Configuration& a, const Configuration& b, double t,
                          bool circular_theta = false);

}  // namespace defvol
