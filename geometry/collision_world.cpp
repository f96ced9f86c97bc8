#include "geometry/collision_world.h"

#include <btBulletCollisionCommon.h>

#include <algorithm>
#include <array>
#include <cassert>
#include <cmath>
#include <limits>
#include <optional>
#include <vector>

#include "geometry/cylinder_collision_algorithm.h"
#include "geometry/gjk.h"
#include "geometry/triangle_bvh.h"

namespace defvol {

namespace {

btVector3 bt(const Eigen::Vector3d& v) {
  return {v.x(), v.y(), v.z()};
}

btTransform bt(const Eigen::Isometry3d& pose) {
  const Eigen::Matrix3d& R = pose.linear();
  btMatrix3x3 basis(R(0, 0), R(0, 1), R(0, 2), R(1, 0), R(1, 1), R(1, 2), R(2, 0), R(2, 1),
                    R(2, 2));
  return btTransform(basis, bt(Eigen::Vector3d(pose.translation())));
}

// Filter groups: cells meet obstacles, never each other. Meshes are measured by their own trees
// (triangle_bvh.h), not by Bullet's contact tests, which gather every triangle within a query's
// radius; Bullet still casts the rays that tell inside from outside, and measures a cell that
// cuts a mesh (its penetration depth).
constexpr int kObstacleGroup = 1;
constexpr int kCellGroup = 2;
constexpr int kMeshGroup = 4;

// The cell hulls carry margin m: Bullet then tests the hull grown by m, whose distance to a
// convex piece is the hull's minus m. Growing by the query's own radius turns "nearer than m"
// into "touching", which Bullet reports reliably, and the hull's true distance is the reported
// one plus m. Obstacles keep no margin, so their surfaces are exactly the given ones (Bullet's
// 0.04 default would grow every box by 4 cm).
struct MinDistance : btCollisionWorld::ContactResultCallback {
  double min = std::numeric_limits<double>::infinity();
  MinDistance() {
    m_collisionFilterGroup = kCellGroup;
    m_collisionFilterMask = kObstacleGroup;
  }
  btScalar addSingleResult(btManifoldPoint& cp, const btCollisionObjectWrapper*, int, int,
                           const btCollisionObjectWrapper*, int, int) override {
    min = std::min(min, static_cast<double>(cp.getDistance()));
    return 0;
  }
};

// The smallest reported distance per obstacle; obstacles carry their index as user index.
struct MinDistancePerObstacle : btCollisionWorld::ContactResultCallback {
  std::vector<double> min;
  explicit MinDistancePerObstacle(size_t obstacles)
      : min(obstacles, std::numeric_limits<double>::infinity()) {
    m_collisionFilterGroup = kCellGroup;
    m_collisionFilterMask = kObstacleGroup;
  }
  btScalar addSingleResult(btManifoldPoint& cp, const btCollisionObjectWrapper* a, int, int,
                           const btCollisionObjectWrapper* b, int, int) override {
    // contactTest(cell) puts the cell first; the obstacle is the other one.
    const int index = b->getCollisionObject()->getUserIndex();
    const int other = a->getCollisionObject()->getUserIndex();
    const int obstacle = index >= 0 ? index : other;
    if (obstacle >= 0 && static_cast<size_t>(obstacle) < min.size())
      min[obstacle] = std::min(min[obstacle], static_cast<double>(cp.getDistance()));
    return 0;
  }
};

}  // namespace

struct CollisionWorld::Impl {
  // Declared in construction order; destroyed in reverse, world first (Bullet's rule).
  btDefaultCollisionConfiguration configuration;
  btCollisionDispatcher dispatcher{&configuration};
  btDbvtBroadphase broadphase;
  btCollisionWorld world{&dispatcher, &broadphase, &configuration};
  // Cells and probe spheres against cylinders: exact distances (cylinder_collision_algorithm.h).
  CylinderCollisionAlgorithm::CreateFunc cylinder_pairs;

  Impl() {
    for (const int other : {CONVEX_HULL_SHAPE_PROXYTYPE, SPHERE_SHAPE_PROXYTYPE}) {
      dispatcher.registerClosestPointsCreateFunc(other, CYLINDER_SHAPE_PROXYTYPE, &cylinder_pairs);
      dispatcher.registerClosestPointsCreateFunc(CYLINDER_SHAPE_PROXYTYPE, other, &cylinder_pairs);
    }
  }

  struct Obstacle {
    // Shared with clones: Bullet's shapes and the trees are read-only during queries.
    std::shared_ptr<btTriangleMesh> triangles;  // meshes only
    std::shared_ptr<const TriangleBvh> tree;    // meshes only, in world coordinates
    std::shared_ptr<btCollisionShape> shape;
    std::unique_ptr<btCollisionObject> object;
    bool closed = false;
  };
  std::vector<Obstacle> obstacles;

  CellCorners cell_corners;  // the body's cells, kept for clones
  Points rest;               // the body's rest points, kept for clones
  std::vector<std::unique_ptr<btConvexHullShape>> hulls;
  std::vector<std::unique_ptr<btCollisionObject>> cells;
  std::vector<CellHull> placed;  // each cell's corners where the body was last placed [world]
  // The body's first point where it was last placed [world]: the probe for "inside a closed
  // mesh". None without a body.
  std::optional<Eigen::Vector3d> probe;
  double cell_margin = 0.0;

  ~Impl() {
    for (auto& c : cells)
      world.removeCollisionObject(c.get());
    for (auto& o : obstacles)
      world.removeCollisionObject(o.object.get());
  }

  int add(Obstacle o, const Eigen::Isometry3d& at) { return add(std::move(o), bt(at)); }

  int add(Obstacle o, const btTransform& at) {
    if (o.shape->getMargin() != 0.0)  // a clone's shared shape already has none
      o.shape->setMargin(0.0);
    o.object = std::make_unique<btCollisionObject>();
    o.object->setCollisionShape(o.shape.get());
    o.object->setWorldTransform(at);
    o.object->setUserIndex(static_cast<int>(obstacles.size()));
    world.addCollisionObject(o.object.get(), o.tree ? kMeshGroup : kObstacleGroup, kCellGroup);
    obstacles.push_back(std::move(o));
    return static_cast<int>(obstacles.size()) - 1;
  }

  // The hulls' margin persists between queries and shape updates (recalcLocalAabb includes it),
  // so bounds are only recomputed here when a query asks for a different radius.
  void setCellMargin(double margin) {
    if (margin == cell_margin)
      return;
    cell_margin = margin;
    for (size_t c = 0; c < cells.size(); ++c) {
      hulls[c]->setMargin(static_cast<btScalar>(margin));
      hulls[c]->recalcLocalAabb();
      world.updateSingleAabb(cells[c].get());
    }
  }

  // Smallest reported distance over all cells, with the hulls grown by margin.
  double minReported(double margin) {
    setCellMargin(margin);
    MinDistance result;
    for (auto& c : cells)
      world.contactTest(c.get(), result);
    return result.min;
  }

  // Is the body inside a closed mesh? With no contact found, a cell straddles no surface, so
  // one point tells for the whole connected body: the parity of a ray's surface crossings.
  bool insideClosedMesh() { return probe && insideClosedMesh(*probe); }

  // Directions unlikely to graze an edge or a vertex of a hand-made mesh, and no two alike in
  // any ratio of two components: a ray travelling in a plane through an axis-aligned edge
  // grazes it wherever it starts on that plane, so two rays with one ratio graze together
  // (two with x:z near 1 both grazed the edge of flat_slot's slot from a point inside it).
  inline static const std::array<Eigen::Vector3d, 3> kDirections = {
      Eigen::Vector3d(0.5901, 0.5519, 0.5893).normalized(),
      Eigen::Vector3d(-0.2113, 0.8612, -0.3622).normalized(),
      Eigen::Vector3d(0.7374, -0.2219, -0.6380).normalized()};

  // Is point p inside a closed mesh: the parity of a ray's surface crossings.
  bool insideClosedMesh(const Eigen::Vector3d& p) { return insideClosedMesh(p, -1); }

  // The same for one obstacle (only >= 0) or any, by the majority of three rays. One ray is not
  // enough: Bullet widens each triangle a little for its ray test, so a ray passing near an
  // edge may hit both triangles there at points microns apart, and one crossing counts twice.
  bool insideClosedMesh(const Eigen::Vector3d& p, int only) {
    const std::vector<bool> inside = insideEach(p, only);
    return std::any_of(inside.begin(), inside.end(), [](bool b) { return b; });
  }

  // Per obstacle (only obstacle `only` when it is >= 0): is p inside it, by the majority of the
  // three rays, each cast once for all obstacles.
  std::vector<bool> insideEach(const Eigen::Vector3d& p, int only) {
    bool any_closed = false;
    for (size_t i = 0; i < obstacles.size(); ++i)
      any_closed = any_closed || (obstacles[i].closed && (only < 0 || int(i) == only));
    if (!any_closed)
      return std::vector<bool>(obstacles.size(), false);
    std::vector<int> odd(obstacles.size(), 0);
    for (const Eigen::Vector3d& dir : kDirections) {
      const std::vector<bool> parity = crossingParity(p, dir, only);
      for (size_t i = 0; i < obstacles.size(); ++i)
        odd[i] += parity[i] ? 1 : 0;
    }
    std::vector<bool> inside(obstacles.size());
    for (size_t i = 0; i < obstacles.size(); ++i)
      inside[i] = odd[i] >= 2;
    return inside;
  }

  // Per obstacle: is the number of surface crossings of the ray from p along dir odd (closed
  // obstacles only, or only obstacle `only` when it is >= 0)?
  std::vector<bool> crossingParity(const Eigen::Vector3d& p, const Eigen::Vector3d& dir, int only) {
    btCollisionWorld::AllHitsRayResultCallback hits(bt(p), bt(Eigen::Vector3d(p + 1e4 * dir)));
    hits.m_collisionFilterGroup = kCellGroup;
    hits.m_collisionFilterMask = kObstacleGroup | kMeshGroup;
    world.rayTest(hits.m_rayFromWorld, hits.m_rayToWorld, hits);
    std::vector<bool> parity(obstacles.size(), false);
    for (size_t i = 0; i < obstacles.size(); ++i) {
      const Obstacle& o = obstacles[i];
      if (!o.closed || (only >= 0 && int(i) != only))
        continue;
      std::vector<double> fractions;
      for (int h = 0; h < hits.m_collisionObjects.size(); ++h)
        if (hits.m_collisionObjects[h] == o.object.get())
          fractions.push_back(hits.m_hitFractions[h]);
      std::sort(fractions.begin(), fractions.end());
      // A crossing through a shared edge is reported by both triangles: count it once.
      fractions.erase(std::unique(fractions.begin(), fractions.end(),
                                  [](double a, double b) { return std::abs(a - b) < 1e-12; }),
                      fractions.end());
      parity[i] = fractions.size() % 2 == 1;
    }
    return parity;
  }

  // The smallest distance from a cell to mesh obstacle o [m], when below bound (else the
  // bound): by the obstacle's tree, or, for a cell that cuts the mesh, by Bullet with the hulls
  // grown by `grown` (its penetration depth, at most 0).
  double meshDistance(size_t o, size_t cell, double bound, double grown) {
    const TriangleBvh::Nearest n = obstacles[o].tree->nearest({placed[cell].data(), 8}, bound);
    if (!n.overlap)
      return n.distance;
    setCellMargin(grown);
    MinDistance pair;
    world.contactPairTest(cells[cell].get(), obstacles[o].object.get(), pair);
    return std::isfinite(pair.min) ? std::min(pair.min + grown, 0.0) : 0.0;
  }

  // The smallest distance from any cell to any mesh obstacle, when below bound (else the bound).
  double nearestMesh(double bound, double grown) {
    double best = bound;
    for (size_t o = 0; o < obstacles.size(); ++o)
      if (obstacles[o].tree)
        for (size_t c = 0; c < cells.size(); ++c)
          best = std::min(best, meshDistance(o, c, best, grown));
    return best;
  }

  // Is some cell within margin of a mesh obstacle? Exactly when nearestMesh(bound) <= margin for
  // a bound above it: the trees find the same smallest distance below any bound.
  bool nearMesh(double margin) {
    const double above = std::nextafter(margin, std::numeric_limits<double>::infinity());
    for (size_t o = 0; o < obstacles.size(); ++o)
      if (obstacles[o].tree)
        for (size_t c = 0; c < cells.size(); ++c)
          if (obstacles[o].tree->nearest({placed[c].data(), 8}, above).distance <= margin)
            return true;
    return false;
  }
};

CollisionWorld::CollisionWorld() : impl_(std::make_unique<Impl>()) {}
CollisionWorld::~CollisionWorld() = default;

int CollisionWorld::addBox(const Eigen::Vector3d& half_extents, const Eigen::Isometry3d& pose) {
  Impl::Obstacle o;
  o.shape = std::make_shared<btBoxShape>(bt(half_extents));
  return impl_->add(std::move(o), pose);
}

int CollisionWorld::addSphere(double radius, const Eigen::Isometry3d& pose) {
  Impl::Obstacle o;
  o.shape = std::make_shared<btSphereShape>(static_cast<btScalar>(radius));
  return impl_->add(std::move(o), pose);
}

int CollisionWorld::addCylinder(double radius, double half_height, const Eigen::Isometry3d& pose) {
  Impl::Obstacle o;
  o.shape = std::make_shared<btCylinderShapeZ>(btVector3(radius, radius, half_height));
  return impl_->add(std::move(o), pose);
}

int CollisionWorld::addMesh(const TriangleMesh& mesh, const Eigen::Isometry3d& pose,
                            const Eigen::Vector3d& scale) {
  Impl::Obstacle o;
  o.triangles =
      std::make_shared<btTriangleMesh>(/*use32bitIndices=*/true, /*use4componentVertices=*/false);
  for (int f = 0; f < mesh.F.rows(); ++f) {
    btVector3 v[3];
    for (int k = 0; k < 3; ++k)
      v[k] = bt(Eigen::Vector3d(mesh.V.row(mesh.F(f, k)).transpose().cwiseProduct(scale)));
    o.triangles->addTriangle(v[0], v[1], v[2]);
  }
  o.shape = std::make_shared<btBvhTriangleMeshShape>(o.triangles.get(), true);
  o.closed = isClosed(mesh);
  TriangleMesh placed = mesh;  // as Bullet has it: scaled, then posed
  for (Eigen::Index v = 0; v < placed.V.rows(); ++v)
    placed.V.row(v) =
        (pose * Eigen::Vector3d(mesh.V.row(v).transpose().cwiseProduct(scale))).transpose();
  o.tree = std::make_shared<const TriangleBvh>(placed);
  return impl_->add(std::move(o), pose);
}

std::unique_ptr<CollisionWorld> CollisionWorld::clone() const {
  auto copy = std::make_unique<CollisionWorld>();
  for (const Impl::Obstacle& o : impl_->obstacles) {
    Impl::Obstacle shared;
    shared.triangles = o.triangles;
    shared.tree = o.tree;
    shared.shape = o.shape;
    shared.closed = o.closed;
    copy->impl_->add(std::move(shared), o.object->getWorldTransform());
  }
  if (impl_->rest.rows() > 0)
    copy->setBody(impl_->cell_corners, impl_->rest);
  return copy;
}

int CollisionWorld::obstacleCount() const {
  return static_cast<int>(impl_->obstacles.size());
}

void CollisionWorld::setBody(const CellCorners& cells, const Points& rest) {
  assert(rest.rows() > 0 && (cells.size() == 0 || cells.maxCoeff() < rest.rows()));
  Impl& w = *impl_;
  for (auto& c : w.cells)
    w.world.removeCollisionObject(c.get());
  w.cells.clear();
  w.hulls.clear();
  w.placed.assign(static_cast<size_t>(cells.rows()), CellHull{});
  w.cell_corners = cells;
  w.rest = rest;
  for (Eigen::Index c = 0; c < cells.rows(); ++c) {
    auto hull = std::make_unique<btConvexHullShape>();
    for (int n = 0; n < 8; ++n)
      hull->addPoint(bt(Eigen::Vector3d(rest.row(cells(c, n)).transpose())), false);
    hull->setMargin(static_cast<btScalar>(w.cell_margin));
    hull->recalcLocalAabb();
    auto object = std::make_unique<btCollisionObject>();
    object->setCollisionShape(hull.get());
    object->setUserIndex(-1);  // not an obstacle
    w.world.addCollisionObject(object.get(), kCellGroup, kObstacleGroup);
    w.hulls.push_back(std::move(hull));
    w.cells.push_back(std::move(object));
  }
  placeBody(rest, Eigen::Isometry3d::Identity());
}

void CollisionWorld::placeBody(const Points& X, const Eigen::Isometry3d& pose) {
  Impl& w = *impl_;
  assert(X.rows() == w.rest.rows() && X.rows() > 0);
  w.probe = pose * Eigen::Vector3d(X.row(0).transpose());
  const btTransform transform = bt(pose);
  for (size_t c = 0; c < w.cells.size(); ++c) {
    btVector3* points = w.hulls[c]->getUnscaledPoints();
    for (int n = 0; n < 8; ++n) {
      const Eigen::Vector3d x = X.row(w.cell_corners(static_cast<Eigen::Index>(c), n)).transpose();
      points[n] = bt(x);
      w.placed[c][n] = pose * x;
    }
    // Moving a hull's points leaves its cached bounds stale: recompute them, then the world's
    // box, or the broadphase misses the contact.
    w.hulls[c]->recalcLocalAabb();
    w.cells[c]->setWorldTransform(transform);
    w.world.updateSingleAabb(w.cells[c].get());
  }
}

bool CollisionWorld::inCollision(double margin) {
  assert(margin >= 0.0);
  // A hair of margin keeps exact touching (distance 0) on the reported side.
  const double m = std::max(margin, 1e-9);
  return impl_->minReported(m) <= 0.0 || impl_->nearMesh(m) || impl_->insideClosedMesh();
}

double CollisionWorld::pointClearance(const Eigen::Vector3d& p, double max_distance) {
  assert(max_distance > 0.0);
  // A probe sphere of radius max_distance: Bullet reports its distance to a piece as the
  // point's minus the radius. It needs no place in the world for a contact test.
  btSphereShape sphere(static_cast<btScalar>(max_distance));
  btCollisionObject probe;
  probe.setCollisionShape(&sphere);
  probe.setWorldTransform(bt(Eigen::Isometry3d(Eigen::Translation3d(p))));
  MinDistance result;
  impl_->world.contactTest(&probe, result);
  double d =
      std::isfinite(result.min) ? std::min(result.min + max_distance, max_distance) : max_distance;
  for (const Impl::Obstacle& o : impl_->obstacles)
    if (o.tree)
      d = std::min(d, o.tree->nearest({&p, 1}, d).distance);
  // Inside a closed mesh or a solid primitive: the distance out, negative.
  if (impl_->insideClosedMesh(p))
    return d < max_distance ? -d : -max_distance;
  return d;
}

std::vector<double> CollisionWorld::clearances(double max_distance) {
  assert(max_distance > 0.0);
  Impl& w = *impl_;
  w.setCellMargin(max_distance);
  MinDistancePerObstacle result(w.obstacles.size());
  for (auto& c : w.cells)
    w.world.contactTest(c.get(), result);
  std::vector<double> out(w.obstacles.size());
  const std::vector<bool> inside =
      w.probe ? w.insideEach(*w.probe, -1) : std::vector<bool>(w.obstacles.size(), false);
  for (size_t i = 0; i < out.size(); ++i) {
    const double reported = result.min[i];
    double distance =
        std::isfinite(reported) ? std::min(reported + max_distance, max_distance) : max_distance;
    if (w.obstacles[i].tree)
      for (size_t c = 0; c < w.cells.size(); ++c)
        distance = std::min(distance, w.meshDistance(i, c, distance, max_distance));
    out[i] = distance > 0.0 && inside[i] ? -distance : distance;
  }
  return out;
}

double CollisionWorld::clearance(double max_distance) {
  assert(max_distance > 0.0);
  const double reported = impl_->minReported(max_distance);
  double distance =
      std::isfinite(reported) ? std::min(reported + max_distance, max_distance) : max_distance;
  distance = std::min(distance, impl_->nearestMesh(distance, max_distance));
  // Apart from every surface the lattice is wholly inside a closed mesh or wholly outside, and
  // one mass tells which, as inCollision() asks: near a surface is not outside (a pipe inside a
  // solid, near its face, is in collision), so the two agree that clearance() <= margin exactly
  // when inCollision(margin). (They did not, and a rigid motion certified by clearance() failed
  // the path's check by inCollision().)
  return distance > 0.0 && impl_->insideClosedMesh() ? -distance : distance;
}

bool CollisionWorld::Placed::inCollision(double margin) {
  world_->placeBody(*X_, pose_);
  return world_->inCollision(margin);
}

double CollisionWorld::Placed::clearance(double max_distance) {
  world_->placeBody(*X_, pose_);
  return world_->clearance(max_distance);
}

std::vector<double> CollisionWorld::Placed::clearances(double max_distance) {
  world_->placeBody(*X_, pose_);
  return world_->clearances(max_distance);
}

}  // namespace defvol
