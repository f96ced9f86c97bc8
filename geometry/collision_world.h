#pragma once
// Static obstacles and the deformed lattice in one Bullet collision world (btCollisionWorld with
// a btDbvtBroadphase, double precision; distances to cylinders by cylinder_distance.h, exact
// where Bullet's are not). The body enters as plain data — points and the 8 corners of each
// convex cell — one convex hull per cell, updated in place for every shape and pose; cells are
// tested against obstacles only (self-intersection is the shape checks' own, solve/shape_checks.h).
// Not thread-safe: one world per thread.

#include <Eigen/Geometry>
#include <memory>
#include <vector>

#include "geometry/points.h"
#include "geometry/triangle_mesh.h"

namespace defvol {

class CollisionWorld {
 public:
  CollisionWorld();
  ~CollisionWorld();
  CollisionWorld(const CollisionWorld&) = delete;
  CollisionWorld& operator=(const CollisionWorld&) = delete;

  /// Obstacles, fixed in the world. Each returns its index. Primitives are centred on the pose's
  /// origin; the cylinder's axis is the pose's z.
  int addBox(const Eigen::Vector3d& half_extents, const Eigen::Isometry3d& pose);
  int addSphere(double radius, const Eigen::Isometry3d& pose);
  int addCylinder(double radius, double half_height, const Eigen::Isometry3d& pose);
  /// A triangle mesh (BVH), scaled per axis, then posed. A closed mesh also has an inside.
  int addMesh(const TriangleMesh& mesh, const Eigen::Isometry3d& pose,
              const Eigen::Vector3d& scale = Eigen::Vector3d::Ones());
  int obstacleCount() const;
  /// A world with the same obstacles (sharing their read-only shapes) and the same lattice, for
  /// another thread: a world answers one query at a time, but clones answer in parallel, and
  /// exactly as the original would.
  std::unique_ptr<CollisionWorld> clone() const;

  /// The body: one convex hull per cell, over these points at rest (copied; placed at rest).
  ///   cells  #C by 8 corner indices into rest
  ///   rest   #P by 3 points, P > 0
  void setBody(const CellCorners& cells, const Points& rest);

  /// The body as the shape X (#P by 3, in its own frame) placed at pose in the world: the handle
  /// every body query goes through. Each query places the body first, so it answers for this
  /// placement alone, whatever was asked before (the world keeps no pose between queries).
  class Placed {
   public:
    /// Is any cell closer than margin ≥ 0 to an obstacle, overlapping it, or inside a closed
    /// mesh?
    bool inCollision(double margin = 0.0);
    /// The smallest distance between a cell and an obstacle [m], negative for penetration depth
    /// or inside a closed mesh, and at most max_distance (returned when nothing is nearer). For
    /// any max_distance > margin: clearance(max_distance) <= margin exactly when
    /// inCollision(margin).
    double clearance(double max_distance);
    /// clearance(max_distance) per obstacle, in the order they were added (#obstacles).
    std::vector<double> clearances(double max_distance);

   private:
    friend class CollisionWorld;
    Placed(CollisionWorld& world, const Points& X, const Eigen::Isometry3d& pose)
        : world_(&world), X_(&X), pose_(pose) {}
    CollisionWorld* world_;
    const Points* X_;  // the caller's, alive while the handle is used
    Eigen::Isometry3d pose_;
  };
  /// The body (setBody first) as shape X at pose.
  Placed at(const Points& X, const Eigen::Isometry3d& pose) { return {*this, X, pose}; }

  /// The distance from point p [world] to the nearest obstacle [m], at most max_distance;
  /// negative (at least -max_distance) inside a closed mesh or a solid primitive.
  double pointClearance(const Eigen::Vector3d& p, double max_distance);

 private:
  void placeBody(const Points& X, const Eigen::Isometry3d& pose);
  bool inCollision(double margin);
  double clearance(double max_distance);
  std::vector<double> clearances(double max_distance);

  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace defvol
