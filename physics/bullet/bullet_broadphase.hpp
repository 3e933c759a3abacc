// The broadphase of the tuned Bullet world, in two parts:
// - ParkingBroadphase wraps a Bullet broadphase (dbvt or axis sweep) and keeps the objects whose
//   filter mask is empty (strings, curtains: they collide with nothing) out of it, in "parked"
//   proxies that only remember their box. Bullet would otherwise refit and query its tree for
//   every moving string each tick (a string's box spans dozens of balloons) only to have the
//   filter reject every pair it finds: at 2,000 balloons that was a third of the step.
// - PairCache is Bullet's hashed pair cache that knows parked proxies have no pairs and can
//   sweep the pairs of many proxies in one pass, so that removing k objects costs one pass over
//   the pairs instead of 2k (Bullet's removeCollisionObject scans every pair twice per object).
#pragma once

#include <BulletCollision/BroadphaseCollision/btBroadphaseInterface.h>
#include <BulletCollision/BroadphaseCollision/btOverlappingPairCache.h>

#include <memory>
#include <unordered_set>

namespace lahaut::bullet {

class PairCache : public btHashedOverlappingPairCache {
 public:
  void cleanProxyFromPairs(btBroadphaseProxy* proxy, btDispatcher* dispatcher) override;
  void removeOverlappingPairsContainingProxy(btBroadphaseProxy* proxy,
                                             btDispatcher* dispatcher) override;
  // Removes every pair that has one of these proxies (freeing the pairs' algorithms and
  // manifolds); until each proxy is destroyed, Bullet's own scans for it are skipped.
  void sweep(const std::unordered_set<const btBroadphaseProxy*>& proxies, btDispatcher* dispatcher);

  static bool parked(const btBroadphaseProxy* proxy) { return proxy->m_uniqueId < 0; }

 private:
  std::unordered_set<const btBroadphaseProxy*> swept_;
};

class ParkingBroadphase : public btBroadphaseInterface {
 public:
  explicit ParkingBroadphase(std::unique_ptr<btBroadphaseInterface> inner);
  ~ParkingBroadphase() override;

  btBroadphaseProxy* createProxy(const btVector3& aabb_min, const btVector3& aabb_max, int shape_type,
                                 void* user, int group, int mask, btDispatcher* dispatcher) override;
  void destroyProxy(btBroadphaseProxy* proxy, btDispatcher* dispatcher) override;
  void setAabb(btBroadphaseProxy* proxy, const btVector3& aabb_min, const btVector3& aabb_max,
               btDispatcher* dispatcher) override;
  void getAabb(btBroadphaseProxy* proxy, btVector3& aabb_min, btVector3& aabb_max) const override;
  void rayTest(const btVector3& from, const btVector3& to, btBroadphaseRayCallback& callback,
               const btVector3& aabb_min, const btVector3& aabb_max) override;
  void aabbTest(const btVector3& aabb_min, const btVector3& aabb_max,
                btBroadphaseAabbCallback& callback) override;
  void calculateOverlappingPairs(btDispatcher* dispatcher) override;
  btOverlappingPairCache* getOverlappingPairCache() override;
  const btOverlappingPairCache* getOverlappingPairCache() const override;
  void getBroadphaseAabb(btVector3& aabb_min, btVector3& aabb_max) const override;
  void resetPool(btDispatcher* dispatcher) override;
  void printStats() override;

  int parked_count() const { return parked_; }

 private:
  std::unique_ptr<btBroadphaseInterface> inner_;
  int parked_ = 0;
  int next_parked_id_ = -1;
};

}  // namespace lahaut::bullet
