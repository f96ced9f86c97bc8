#include "geometry/cylinder_collision_algorithm.h"

#include <BulletCollision/NarrowPhaseCollision/btGjkEpa2.h>

#include <Eigen/Geometry>
#include <cassert>
#include <new>

#include "geometry/cylinder_distance.h"

namespace defvol {

namespace {

Eigen::Vector3d eigen(const btVector3& v) {
  return {v.x(), v.y(), v.z()};
}

btVector3 bt(const Eigen::Vector3d& v) {
  return {v.x(), v.y(), v.z()};
}

/// The other side of the pair as points whose hull, grown by `margin`, is the shape.
struct RoundedHull {
  Eigen::Matrix<double, Eigen::Dynamic, 3> points;  // #P by 3, the shape's own frame
  double margin = 0.0;
};

RoundedHull roundedHull(const btCollisionShape* shape) {
  RoundedHull h;
  if (shape->getShapeType() == SPHERE_SHAPE_PROXYTYPE) {
    h.points = Eigen::RowVector3d::Zero();
    h.margin = static_cast<const btSphereShape*>(shape)->getRadius();
    return h;
  }
  assert(shape->getShapeType() == CONVEX_HULL_SHAPE_PROXYTYPE);
  const auto* hull = static_cast<const btConvexHullShape*>(shape);
  h.points.resize(hull->getNumPoints(), 3);
  for (int i = 0; i < hull->getNumPoints(); ++i)
    h.points.row(i) = eigen(hull->getScaledPoint(i)).transpose();
  h.margin = hull->getMargin();
  return h;
}

Eigen::Isometry3d eigen(const btTransform& t) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c)
      T.linear()(r, c) = t.getBasis()[r][c];
  T.translation() = eigen(t.getOrigin());
  return T;
}

}  // namespace

CylinderCollisionAlgorithm::CylinderCollisionAlgorithm(
    const btCollisionAlgorithmConstructionInfo& ci, const btCollisionObjectWrapper* body0,
    const btCollisionObjectWrapper* body1)
    : btCollisionAlgorithm(ci) {
  manifold_ =
      m_dispatcher->getNewManifold(body0->getCollisionObject(), body1->getCollisionObject());
}

CylinderCollisionAlgorithm::~CylinderCollisionAlgorithm() {
  if (manifold_)
    m_dispatcher->releaseManifold(manifold_);
}

void CylinderCollisionAlgorithm::getAllContactManifolds(btManifoldArray& manifolds) {
  if (manifold_)
    manifolds.push_back(manifold_);
}

void CylinderCollisionAlgorithm::processCollision(const btCollisionObjectWrapper* body0,
                                                  const btCollisionObjectWrapper* body1,
                                                  const btDispatcherInfo&,
                                                  btManifoldResult* result) {
  result->setPersistentManifold(manifold_);
  const bool cylinder_first =
      body0->getCollisionShape()->getShapeType() == CYLINDER_SHAPE_PROXYTYPE;
  const btCollisionObjectWrapper* cyl = cylinder_first ? body0 : body1;
  const btCollisionObjectWrapper* other = cylinder_first ? body1 : body0;
  const auto* cylinder = static_cast<const btCylinderShape*>(cyl->getCollisionShape());
  assert(cylinder->getUpAxis() == 2 && cylinder->getMargin() == 0.0);
  const btVector3 half = cylinder->getHalfExtentsWithMargin();

  const Eigen::Isometry3d C = eigen(cyl->getWorldTransform());
  const Eigen::Isometry3d O = eigen(other->getWorldTransform());
  RoundedHull h = roundedHull(other->getCollisionShape());
  const Eigen::Isometry3d to_cylinder = C.inverse() * O;
  h.points = (h.points * to_cylinder.linear().transpose()).rowwise() +
             to_cylinder.translation().transpose();
  const CylinderDistance d = hullCylinderDistance(h.points, half.x(), half.z());

  // Bullet's convention: the normal on body 1 pointing to body 0, the point on body 1.
  btVector3 normal_on_1, point_on_1;
  double distance;
  if (!d.overlap) {
    const Eigen::Vector3d n = C.linear() * (d.on_hull - d.on_cylinder).normalized();
    const Eigen::Vector3d on_cylinder = C * d.on_cylinder;
    const Eigen::Vector3d on_other = C * d.on_hull - h.margin * n;
    distance = d.distance - h.margin;
    normal_on_1 = bt(cylinder_first ? Eigen::Vector3d(-n) : n);
    point_on_1 = bt(cylinder_first ? on_other : on_cylinder);
  } else {
    // The cores overlap: the depth is Bullet's (EPA); any negative distance is a collision.
    btGjkEpaSolver2::sResults r;
    const auto* a = static_cast<const btConvexShape*>(body0->getCollisionShape());
    const auto* b = static_cast<const btConvexShape*>(body1->getCollisionShape());
    if (btGjkEpaSolver2::Penetration(a, body0->getWorldTransform(), b, body1->getWorldTransform(),
                                     btVector3(1, 0, 0), r) &&
        r.distance < 0.0) {
      distance = r.distance;
      normal_on_1 = -r.normal;
      point_on_1 = r.witnesses[1];
    } else {
      distance = -h.margin;  // EPA failed on a touching pair: at least the margin deep
      normal_on_1 = btVector3(1, 0, 0);
      point_on_1 = body1->getWorldTransform().getOrigin();
    }
  }
  result->addContactPoint(normal_on_1, point_on_1, distance);
}

btCollisionAlgorithm* CylinderCollisionAlgorithm::CreateFunc::CreateCollisionAlgorithm(
    btCollisionAlgorithmConstructionInfo& ci, const btCollisionObjectWrapper* body0,
    const btCollisionObjectWrapper* body1) {
  void* memory = ci.m_dispatcher1->allocateCollisionAlgorithm(sizeof(CylinderCollisionAlgorithm));
  return new (memory) CylinderCollisionAlgorithm(ci, body0, body1);
}

}  // namespace defvol
