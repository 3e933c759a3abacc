// The Bullet world itself: collision configuration, broadphase, solvers, the ground slab and the
// house, and their orderly teardown.
#include <BulletCollision/BroadphaseCollision/btAxisSweep3.h>

#include <algorithm>

#include "bullet_broadphase.hpp"
#include "bullet_convert.hpp"
#include "bullet_pair_algorithm.hpp"
#include "bullet_house_shape.hpp"
#include "bullet_soft_solver.hpp"
#include "bullet_scene.hpp"
#include "forces.hpp"

namespace lahaut::bullet {

void install_tick_callbacks(Scene& s);  // bullet_ticks.cpp

namespace {

std::unique_ptr<btRigidBody> make_static_box(btCollisionShape* shape, const btVector3& centre,
                                             double friction) {
  btRigidBody::btRigidBodyConstructionInfo info(0.0f, nullptr, shape, btVector3(0, 0, 0));
  info.m_friction = static_cast<btScalar>(friction);
  info.m_restitution = 0.0f;
  auto body = std::make_unique<btRigidBody>(info);
  btTransform t;
  t.setIdentity();
  t.setOrigin(centre);
  body->setWorldTransform(t);
  return body;
}

}  // namespace

Scene::~Scene() {
  // Everything leaves the world before it is deleted; the world goes before its helpers.
  if (world) {
    std::vector<size_t> all(balloons.size());
    for (size_t i = 0; i < all.size(); ++i) all[i] = i;
    remove_balloons(*this, all);
    for (auto& c : curtains) world->removeSoftBody(c.cloth.get());
    if (house) world->removeRigidBody(house.get());
    if (ground) world->removeRigidBody(ground.get());
  }
  curtains.clear();
  house.reset();
  ground.reset();
  house_shape.reset();
  ground_shape.reset();
  world.reset();
  curtain_info.reset();
  soft_solver.reset();
  solver.reset();
  broadphase.reset();
  pair_cache.reset();  // after the broadphase that used it
  dispatcher.reset();
  pair_create.reset();
  config.reset();
}

namespace {

// Pools sized for the scene: Bullet's default of 4,096 manifolds and algorithms would overflow to
// one heap allocation each beyond a few hundred balloons.
btDefaultCollisionConstructionInfo collision_info(const Scene& s) {
  btDefaultCollisionConstructionInfo info;
  if (s.tuning.balloon_pair_algorithm) {
    const int pairs = std::clamp(4 * s.spec.balloon_capacity(), 4096, 1 << 18);
    info.m_defaultMaxPersistentManifoldPoolSize = pairs;
    info.m_defaultMaxCollisionAlgorithmPoolSize = pairs;
    info.m_customCollisionAlgorithmMaxElementSize = sizeof(BalloonPairAlgorithm);
  }
  return info;
}

std::unique_ptr<btBroadphaseInterface> make_broadphase(Scene& s) {
  const Tuning& t = s.tuning;
  // Bullet's hashed pair cache, plus the sweep that makes removals cheap (used by the plain
  // reference only for its teardown, which is not measured).
  s.pair_cache = std::make_unique<PairCache>();
  btOverlappingPairCache* cache = s.pair_cache.get();
  std::unique_ptr<btBroadphaseInterface> inner;
  if (t.broadphase == BroadphaseKind::kAxisSweep) {
    // The house flies, released balloons rise for a few seconds: a generous box on 32-bit axes
    // (a resolution of 5e-6; objects beyond it still collide, only less efficiently).
    const btScalar r = 1e4;
    const unsigned handles = static_cast<unsigned>(s.spec.balloon_capacity()) * 2u + 64u;
    inner = std::make_unique<bt32BitAxisSweep3>(btVector3(-r, -r, -r), btVector3(r, r, r), handles,
                                                cache);
  } else {
    inner = std::make_unique<btDbvtBroadphase>(cache);
  }
  if (!t.park_unfiltered) return inner;
  return std::make_unique<ParkingBroadphase>(std::move(inner));
}

}  // namespace

void create_world(Scene& s) {
  const SceneSpec& spec = s.spec;
  s.config = std::make_unique<btSoftBodyRigidBodyCollisionConfiguration>(collision_info(s));
  s.dispatcher = std::make_unique<btCollisionDispatcher>(s.config.get());
  if (s.tuning.balloon_pair_algorithm) {
    s.pair_create = std::make_unique<BalloonPairAlgorithm::CreateFunc>(
        s.config->getCollisionAlgorithmCreateFunc(COMPOUND_SHAPE_PROXYTYPE, COMPOUND_SHAPE_PROXYTYPE),
        static_cast<btScalar>(s.tuning.speculative_margin));
    s.dispatcher->registerCollisionCreateFunc(COMPOUND_SHAPE_PROXYTYPE, COMPOUND_SHAPE_PROXYTYPE,
                                              s.pair_create.get());
  }
  s.broadphase = make_broadphase(s);
  s.solver = std::make_unique<btSequentialImpulseConstraintSolver>();
  if (s.tuning.lean_soft_solver)
    s.soft_solver = std::make_unique<LeanSoftBodySolver>();
  else
    s.soft_solver = std::make_unique<btDefaultSoftBodySolver>();
  s.world = std::make_unique<btSoftRigidDynamicsWorld>(
      s.dispatcher.get(), s.broadphase.get(), s.solver.get(), s.config.get(), s.soft_solver.get());
  btContactSolverInfo& si = s.world->getSolverInfo();
  si.m_numIterations = std::max(1, s.tuning.solver_iterations);
  si.m_erp = static_cast<btScalar>(s.tuning.erp);
  si.m_erp2 = static_cast<btScalar>(s.tuning.erp2);
  si.m_splitImpulsePenetrationThreshold = static_cast<btScalar>(s.tuning.split_threshold);
  // Sleeping bodies do not move (everything wakes when the house moves): their boxes need no
  // refresh.
  if (s.tuning.sleeping) s.world->setForceUpdateAllAabbs(false);
  s.world->setGravity(to_bt(spec.gravity));
  btSoftBodyWorldInfo& rope_info = s.world->getWorldInfo();
  rope_info.m_gravity = to_bt(spec.gravity);

  s.curtain_info = std::make_unique<btSoftBodyWorldInfo>();
  s.curtain_info->m_broadphase = s.broadphase.get();
  s.curtain_info->m_dispatcher = s.dispatcher.get();
  s.curtain_info->m_gravity = btVector3(0, static_cast<btScalar>(-spec.curtains.gravity), 0);
  s.curtain_info->m_sparsesdf.Initialize();

  // Ground: a static slab whose top face is the ground plane.
  const double half = std::max(1.0, spec.ground.size) * 0.5;
  s.ground_shape = std::make_unique<btBoxShape>(
      btVector3(static_cast<btScalar>(half), static_cast<btScalar>(kGroundThickness * 0.5),
                static_cast<btScalar>(half)));
  s.ground = make_static_box(
      s.ground_shape.get(),
      btVector3(0, static_cast<btScalar>(spec.ground.height - kGroundThickness * 0.5), 0),
      spec.ground.friction);
  s.ground->setUserIndex(kGroundKind);
  if (s.tuning.default_filter)
    s.world->addRigidBody(s.ground.get());  // Bullet's default filter: static against all
  else
    s.world->addRigidBody(s.ground.get(), kGroundGroup, kHouseGroup | kBalloonGroup);

  // House: a box (or a house mesh's hull) that only translates; its body centre is half its
  // height above the base.
  s.house_shape = make_house_shape(spec.house);
  const btVector3 centre = to_bt(spec.house.position + Vec3{0.0, spec.house.size.y * 0.5, 0.0});
  if (spec.house.fixed) {
    s.house = make_static_box(s.house_shape.get(), centre, 1.0);
  } else {
    btRigidBody::btRigidBodyConstructionInfo info(static_cast<btScalar>(spec.house.mass), nullptr,
                                                  s.house_shape.get(), btVector3(0, 0, 0));
    info.m_friction = 1.0f;  // Bullet multiplies frictions: house on ground = ground.friction
    info.m_restitution = 0.0f;
    s.house = std::make_unique<btRigidBody>(info);
    btTransform t;
    t.setIdentity();
    t.setOrigin(centre);
    s.house->setWorldTransform(t);
    s.house->setAngularFactor(0.0f);
    s.house->setActivationState(DISABLE_DEACTIVATION);
  }
  s.house->setUserIndex(kHouseKind);
  if (s.tuning.default_filter)
    s.world->addRigidBody(s.house.get());
  else
    s.world->addRigidBody(s.house.get(), kHouseGroup, kGroundGroup | kBalloonGroup);

  install_tick_callbacks(s);
}

Vec3 house_base(const Scene& s) {
  return to_vec(s.house->getWorldTransform().getOrigin()) -
         Vec3{0.0, s.spec.house.size.y * 0.5, 0.0};
}

Vec3 house_velocity(const Scene& s) { return to_vec(s.house->getLinearVelocity()); }

void apply_house_forces(Scene& s) {
  if (s.spec.house.fixed) return;
  const Vec3 base = house_base(s);
  const Vec3 v = house_velocity(s);
  // The house's drag sees the gust where it is (air.gusts), as its curtains and balloons do.
  Vec3 f = forces::linear_drag(s.spec.house.drag, v, s.gusts.wind(s.spec.air.wind, base, s.time)) + s.thrust;
  // Under the tethers model the lift comes through the tether constraints; under the seed's, by
  // its formula, with the strings' weight on the house.
  if (!forces::lift_by_tethers(s.spec)) {
    const int n = attached_count(s);
    f += forces::house_lift(s.spec, attached_lift_units(s), base.y) + forces::seed_string_weight(s.spec, n);
  }
  s.house->applyCentralForce(to_bt(f));  // weight: world gravity
}

void clamp_house_to_ground(Scene& s) {
  if (s.spec.house.fixed) return;
  // Bullet's contact leaves a sliver of penetration; the house must never be below the ground.
  btTransform& t = s.house->getWorldTransform();
  const btScalar lowest = static_cast<btScalar>(s.spec.ground.height + s.spec.house.size.y * 0.5);
  if (t.getOrigin().y() < lowest) {
    t.getOrigin().setY(lowest);
    btVector3 v = s.house->getLinearVelocity();
    if (v.y() < 0) {
      v.setY(0);
      s.house->setLinearVelocity(v);
    }
  }
}

}  // namespace lahaut::bullet
