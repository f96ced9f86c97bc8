#pragma once
// Bullet's closest-point query between a lattice cell (a convex hull, grown by its margin) or a
// probe sphere and a cylinder obstacle, answered by hullCylinderDistance() instead of Bullet's
// GJK, whose tolerance makes cylinder distances up to 14 µm optimistic. Registered by the
// collision world for both orders of the pair; every other pair stays Bullet's.
#include <btBulletCollisionCommon.h>

namespace defvol {

class CylinderCollisionAlgorithm : public btCollisionAlgorithm {
 public:
  CylinderCollisionAlgorithm(const btCollisionAlgorithmConstructionInfo& ci,
                             const btCollisionObjectWrapper* body0,
                             const btCollisionObjectWrapper* body1);
  ~CylinderCollisionAlgorithm() override;

  void processCollision(const btCollisionObjectWrapper* body0,
                        const btCollisionObjectWrapper* body1, const btDispatcherInfo& info,
                        btManifoldResult* result) override;
  btScalar calculateTimeOfImpact(btCollisionObject*, btCollisionObject*, const btDispatcherInfo&,
                                 btManifoldResult*) override {
    return 1.0;  // no continuous collision: every query is of one placement
  }
  void getAllContactManifolds(btManifoldArray& manifolds) override;

  struct CreateFunc : btCollisionAlgorithmCreateFunc {
    btCollisionAlgorithm* CreateCollisionAlgorithm(btCollisionAlgorithmConstructionInfo& ci,
                                                   const btCollisionObjectWrapper* body0,
                                                   const btCollisionObjectWrapper* body1) override;
  };

 private:
  btPersistentManifold* manifold_ = nullptr;
};

}  // namespace defvol
