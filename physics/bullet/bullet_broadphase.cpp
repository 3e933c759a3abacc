#include "bullet_broadphase.hpp"

#include <BulletCollision/BroadphaseCollision/btDispatcher.h>

namespace lahaut::bullet {

void PairCache::cleanProxyFromPairs(btBroadphaseProxy* proxy, btDispatcher* dispatcher) {
  if (parked(proxy) || swept_.count(proxy)) return;
  btHashedOverlappingPairCache::cleanProxyFromPairs(proxy, dispatcher);
}

void PairCache::removeOverlappingPairsContainingProxy(btBroadphaseProxy* proxy,
                                                      btDispatcher* dispatcher) {
  if (parked(proxy)) return;
  // Bullet calls this as it destroys the proxy: the last we hear of it.
  if (swept_.erase(proxy)) return;
  btHashedOverlappingPairCache::removeOverlappingPairsContainingProxy(proxy, dispatcher);
}

void PairCache::sweep(const std::unordered_set<const btBroadphaseProxy*>& proxies,
                      btDispatcher* dispatcher) {
  struct Remove : btOverlapCallback {
    const std::unordered_set<const btBroadphaseProxy*>* doomed;
    bool processOverlap(btBroadphasePair& pair) override {
      return doomed->count(pair.m_pProxy0) || doomed->count(pair.m_pProxy1);
    }
  } remove;
  remove.doomed = &proxies;
  // Removes (and cleans) each pair for which the callback says so, in one pass.
  btHashedOverlappingPairCache::processAllOverlappingPairs(&remove, dispatcher);
  for (const btBroadphaseProxy* p : proxies)
    if (!parked(p)) swept_.insert(p);
}

namespace {

// A proxy outside the broadphase: it only remembers its box, for getAabb.
struct ParkedProxy : btBroadphaseProxy {
  ParkedProxy(const btVector3& mn, const btVector3& mx, void* user, int group, int mask)
      : btBroadphaseProxy(mn, mx, user, group, mask) {}
};

}  // namespace

ParkingBroadphase::ParkingBroadphase(std::unique_ptr<btBroadphaseInterface> inner)
    : inner_(std::move(inner)) {}

ParkingBroadphase::~ParkingBroadphase() = default;

btBroadphaseProxy* ParkingBroadphase::createProxy(const btVector3& aabb_min,
                                                  const btVector3& aabb_max, int shape_type,
                                                  void* user, int group, int mask,
                                                  btDispatcher* dispatcher) {
  if (mask != 0)
    return inner_->createProxy(aabb_min, aabb_max, shape_type, user, group, mask, dispatcher);
  auto* p = new ParkedProxy(aabb_min, aabb_max, user, group, mask);
  p->m_uniqueId = next_parked_id_--;  // negative: Bullet's broadphases number theirs from 1
  ++parked_;
  return p;
}

void ParkingBroadphase::destroyProxy(btBroadphaseProxy* proxy, btDispatcher* dispatcher) {
  if (!PairCache::parked(proxy)) return inner_->destroyProxy(proxy, dispatcher);
  delete static_cast<ParkedProxy*>(proxy);
  --parked_;
}

void ParkingBroadphase::setAabb(btBroadphaseProxy* proxy, const btVector3& aabb_min,
                                const btVector3& aabb_max, btDispatcher* dispatcher) {
  if (!PairCache::parked(proxy)) return inner_->setAabb(proxy, aabb_min, aabb_max, dispatcher);
  proxy->m_aabbMin = aabb_min;
  proxy->m_aabbMax = aabb_max;
}

void ParkingBroadphase::getAabb(btBroadphaseProxy* proxy, btVector3& aabb_min,
                                btVector3& aabb_max) const {
  if (!PairCache::parked(proxy)) return inner_->getAabb(proxy, aabb_min, aabb_max);
  aabb_min = proxy->m_aabbMin;
  aabb_max = proxy->m_aabbMax;
}

void ParkingBroadphase::rayTest(const btVector3& from, const btVector3& to,
                                btBroadphaseRayCallback& callback, const btVector3& aabb_min,
                                const btVector3& aabb_max) {
  inner_->rayTest(from, to, callback, aabb_min, aabb_max);  // parked objects are not hit
}

void ParkingBroadphase::aabbTest(const btVector3& aabb_min, const btVector3& aabb_max,
                                 btBroadphaseAabbCallback& callback) {
  inner_->aabbTest(aabb_min, aabb_max, callback);
}

void ParkingBroadphase::calculateOverlappingPairs(btDispatcher* dispatcher) {
  inner_->calculateOverlappingPairs(dispatcher);
}

btOverlappingPairCache* ParkingBroadphase::getOverlappingPairCache() {
  return inner_->getOverlappingPairCache();
}

const btOverlappingPairCache* ParkingBroadphase::getOverlappingPairCache() const {
  return inner_->getOverlappingPairCache();
}

void ParkingBroadphase::getBroadphaseAabb(btVector3& aabb_min, btVector3& aabb_max) const {
  inner_->getBroadphaseAabb(aabb_min, aabb_max);
}

void ParkingBroadphase::resetPool(btDispatcher* dispatcher) { inner_->resetPool(dispatcher); }

void ParkingBroadphase::printStats() { inner_->printStats(); }

}  // namespace lahaut::bullet
