// Balloon against balloon: a Bullet collision algorithm for a pair of two-sphere compounds.
// Bullet's compound-compound algorithm builds a tree per compound, allocates one child algorithm
// and one manifold per child pair when the pair appears, and walks both trees every tick; here
// the four sphere-sphere distances are computed directly into one manifold (one point per
// sphere pair, at most four). Points are kept from tick to tick (so the solver warm-starts from
// the last impulses) and made a little before the spheres touch (speculative contacts, so an
// approach is stopped before it turns into an overlap).
#pragma once

#include <BulletCollision/CollisionDispatch/btActivatingCollisionAlgorithm.h>
#include <BulletCollision/CollisionDispatch/btCollisionCreateFunc.h>

namespace lahaut::bullet {

// Both objects' shapes must be btCompoundShapes of btSphereShapes (a balloon: big sphere at the
// origin, small one below it); other compound pairs go to the fallback create function.
class BalloonPairAlgorithm : public btActivatingCollisionAlgorithm {
 public:
  BalloonPairAlgorithm(const btCollisionAlgorithmConstructionInfo& ci,
                       const btCollisionObjectWrapper* a, const btCollisionObjectWrapper* b,
                       btScalar margin_ratio);
  ~BalloonPairAlgorithm() override;

  void processCollision(const btCollisionObjectWrapper* a, const btCollisionObjectWrapper* b,
                        const btDispatcherInfo& info, btManifoldResult* result) override;
  btScalar calculateTimeOfImpact(btCollisionObject*, btCollisionObject*, const btDispatcherInfo&,
                                 btManifoldResult*) override {
    return 1;
  }
  void getAllContactManifolds(btManifoldArray& out) override;

  struct CreateFunc : btCollisionAlgorithmCreateFunc {
    CreateFunc(btCollisionAlgorithmCreateFunc* fallback, btScalar margin_ratio)
        : fallback(fallback), margin_ratio(margin_ratio) {}
    btCollisionAlgorithm* CreateCollisionAlgorithm(btCollisionAlgorithmConstructionInfo& ci,
                                                   const btCollisionObjectWrapper* a,
                                                   const btCollisionObjectWrapper* b) override;
    btCollisionAlgorithmCreateFunc* fallback;  // Bullet's compound-compound, for other compounds
    btScalar margin_ratio;                     // speculative distance / smaller radius
  };

  static bool is_two_spheres(const btCollisionObjectWrapper* w);

 private:
  btPersistentManifold* manifold_ = nullptr;
  btScalar margin_ratio_;
};

}  // namespace lahaut::bullet
