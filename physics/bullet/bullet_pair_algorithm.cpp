#include "bullet_pair_algorithm.hpp"

#include <BulletCollision/BroadphaseCollision/btDispatcher.h>
#include <BulletCollision/CollisionDispatch/btCollisionObjectWrapper.h>
#include <BulletCollision/CollisionDispatch/btManifoldResult.h>
#include <BulletCollision/CollisionShapes/btCompoundShape.h>
#include <BulletCollision/CollisionShapes/btSphereShape.h>
#include <BulletCollision/NarrowPhaseCollision/btPersistentManifold.h>

#include <algorithm>

namespace lahaut::bullet {

namespace {

struct Spheres {
  btVector3 centre[2];
  btScalar radius[2];
};

Spheres spheres_of(const btCollisionObjectWrapper* w) {
  const auto* shape = static_cast<const btCompoundShape*>(w->getCollisionShape());
  const btTransform& t = w->getWorldTransform();
  Spheres s;
  for (int i = 0; i < 2; ++i) {
    s.centre[i] = t * shape->getChildTransform(i).getOrigin();
    s.radius[i] = static_cast<const btSphereShape*>(shape->getChildShape(i))->getRadius();
  }
  return s;
}

}  // namespace

bool BalloonPairAlgorithm::is_two_spheres(const btCollisionObjectWrapper* w) {
  const btCollisionShape* shape = w->getCollisionShape();
  if (!shape->isCompound()) return false;
  const auto* c = static_cast<const btCompoundShape*>(shape);
  return c->getNumChildShapes() == 2 &&
         c->getChildShape(0)->getShapeType() == SPHERE_SHAPE_PROXYTYPE &&
         c->getChildShape(1)->getShapeType() == SPHERE_SHAPE_PROXYTYPE;
}

BalloonPairAlgorithm::BalloonPairAlgorithm(const btCollisionAlgorithmConstructionInfo& ci,
                                           const btCollisionObjectWrapper* a,
                                           const btCollisionObjectWrapper* b,
                                           btScalar margin_ratio)
    : btActivatingCollisionAlgorithm(ci, a, b), margin_ratio_(margin_ratio) {
  manifold_ = m_dispatcher->getNewManifold(a->getCollisionObject(), b->getCollisionObject());
  // Speculative points lie up to the margin, margin_ratio times the smaller radius, apart;
  // Bullet's default threshold (a fraction of the bodies' size) could call them invalid. Twice
  // the widest the margin can be for these two balloons: in proportion to their size, whatever
  // the scene's units.
  const Spheres s0 = spheres_of(a), s1 = spheres_of(b);
  const btScalar r = std::max(std::max(s0.radius[0], s0.radius[1]), std::max(s1.radius[0], s1.radius[1]));
  manifold_->setContactBreakingThreshold(
      std::max(manifold_->getContactBreakingThreshold(), btScalar(2) * margin_ratio * r));
}

BalloonPairAlgorithm::~BalloonPairAlgorithm() {
  if (manifold_) m_dispatcher->releaseManifold(manifold_);
}

void BalloonPairAlgorithm::getAllContactManifolds(btManifoldArray& out) {
  if (manifold_) out.push_back(manifold_);
}

void BalloonPairAlgorithm::processCollision(const btCollisionObjectWrapper* a,
                                            const btCollisionObjectWrapper* b,
                                            const btDispatcherInfo&, btManifoldResult* result) {
  if (!manifold_) return;
  result->setPersistentManifold(manifold_);
  // Points are kept in the manifold's order of the bodies, whatever order the dispatcher uses.
  const bool swapped = manifold_->getBody0() != a->getCollisionObject();
  const btCollisionObjectWrapper* w0 = swapped ? b : a;
  const btCollisionObjectWrapper* w1 = swapped ? a : b;
  const Spheres s0 = spheres_of(w0), s1 = spheres_of(w1);
  // Many pairs the broadphase hands over are boxes that overlap around spheres that do not: one
  // test of the spheres that bound each balloon answers them.
  {
    const btVector3 m0 = (s0.centre[0] + s0.centre[1]) * btScalar(0.5);
    const btVector3 m1 = (s1.centre[0] + s1.centre[1]) * btScalar(0.5);
    const btScalar b0 = (s0.centre[0] - s0.centre[1]).length() * btScalar(0.5) +
                        std::max(s0.radius[0], s0.radius[1]);
    const btScalar b1 = (s1.centre[0] - s1.centre[1]).length() * btScalar(0.5) +
                        std::max(s1.radius[0], s1.radius[1]);
    const btScalar reach = (b0 + b1) * (1 + margin_ratio_);
    if ((m0 - m1).length2() > reach * reach) {
      if (manifold_->getNumContacts() > 0) manifold_->clearManifold();
      return;
    }
  }

  struct Hit {
    btVector3 normal;  // on sphere j of body 1, toward body 0
    btScalar distance;  // negative: overlap
    bool live = false;
  } hit[2][2];
  for (int i = 0; i < 2; ++i) {
    for (int j = 0; j < 2; ++j) {
      const btVector3 d = s0.centre[i] - s1.centre[j];
      const btScalar reach = s0.radius[i] + s1.radius[j] +
                             margin_ratio_ * std::min(s0.radius[i], s1.radius[j]);
      const btScalar len2 = d.length2();
      if (len2 >= reach * reach) continue;
      const btScalar len = btSqrt(len2);
      Hit& h = hit[i][j];
      h.normal = len > SIMD_EPSILON ? d / len : btVector3(0, 1, 0);
      h.distance = len - s0.radius[i] - s1.radius[j];
      h.live = true;
    }
  }

  // Points whose sphere pair has separated go; the others are updated in place, which keeps
  // their accumulated impulses for warm starting.
  for (int k = manifold_->getNumContacts() - 1; k >= 0; --k) {
    const btManifoldPoint& p = manifold_->getContactPoint(k);
    if (!hit[p.m_index0][p.m_index1].live) manifold_->removeContactPoint(k);
  }
  const btCollisionObject* o0 = w0->getCollisionObject();
  const btCollisionObject* o1 = w1->getCollisionObject();
  const btTransform& t0 = w0->getWorldTransform();
  const btTransform& t1 = w1->getWorldTransform();
  for (int i = 0; i < 2; ++i) {
    for (int j = 0; j < 2; ++j) {
      const Hit& h = hit[i][j];
      if (!h.live) continue;
      const btVector3 on_b = s1.centre[j] + h.normal * s1.radius[j];
      const btVector3 on_a = on_b + h.normal * h.distance;
      btManifoldPoint pt(t0.invXform(on_a), t1.invXform(on_b), h.normal, h.distance);
      pt.m_positionWorldOnA = on_a;
      pt.m_positionWorldOnB = on_b;
      pt.m_combinedFriction = btManifoldResult::calculateCombinedFriction(o0, o1);
      pt.m_combinedRestitution = btManifoldResult::calculateCombinedRestitution(o0, o1);
      btPlaneSpace1(pt.m_normalWorldOnB, pt.m_lateralFrictionDir1, pt.m_lateralFrictionDir2);
      pt.m_index0 = i;
      pt.m_index1 = j;
      int found = -1;
      for (int k = 0; k < manifold_->getNumContacts(); ++k) {
        const btManifoldPoint& p = manifold_->getContactPoint(k);
        if (p.m_index0 == i && p.m_index1 == j) found = k;
      }
      if (found >= 0)
        manifold_->replaceContactPoint(pt, found);
      else
        manifold_->addManifoldPoint(pt);
    }
  }
}

btCollisionAlgorithm* BalloonPairAlgorithm::CreateFunc::CreateCollisionAlgorithm(
    btCollisionAlgorithmConstructionInfo& ci, const btCollisionObjectWrapper* a,
    const btCollisionObjectWrapper* b) {
  if (!is_two_spheres(a) || !is_two_spheres(b))
    return fallback->CreateCollisionAlgorithm(ci, a, b);
  void* mem = ci.m_dispatcher1->allocateCollisionAlgorithm(sizeof(BalloonPairAlgorithm));
  return new (mem) BalloonPairAlgorithm(ci, a, b, margin_ratio);
}

}  // namespace lahaut::bullet
