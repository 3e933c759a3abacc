// Balloons: two-sphere rigid bodies pushed by buoyancy and drag, held within reach of their
// anchor by an inelastic tether, released on demand and removed some seconds later.
#include <algorithm>
#include <cmath>
#include <unordered_set>
#include <vector>

#include "bullet_broadphase.hpp"
#include "bullet_tether.hpp"
#include "bullet_convert.hpp"
#include "bullet_scene.hpp"
#include "canopy_shaper.hpp"
#include "forces.hpp"

namespace lahaut::bullet {

btVector3 balloon_axis(const Balloon& b) {
  return b.body->getWorldTransform().getBasis().getColumn(1);
}

btVector3 knot_position(const Balloon& b) {
  const btScalar down = static_cast<btScalar>(b.init.offset + b.init.small_radius);
  return b.body->getWorldTransform().getOrigin() - balloon_axis(b) * down;
}

int attached_count(const Scene& s) {
  int n = 0;
  for (const auto& b : s.balloons) n += b->attached ? 1 : 0;
  return n;
}

double attached_lift_units(const Scene& s) {
  double units = 0.0;
  for (const auto& b : s.balloons)
    if (b->attached) units += forces::balloon_lift_factor(s.spec, b->init.radius);
  return units;
}

// Bullet multiplies the two restitutions of a contact: sqrt makes balloon on balloon = restitution.
static btScalar balloon_restitution(const SceneSpec& spec) {
  return static_cast<btScalar>(std::sqrt(std::clamp(spec.balloons.restitution, 0.0, 1.0)));
}

void add_balloon(Scene& s, const BalloonInit& init) {
  auto b = std::make_unique<Balloon>();
  b->init = init;
  b->big = std::make_unique<btSphereShape>(static_cast<btScalar>(init.radius));
  b->small = std::make_unique<btSphereShape>(static_cast<btScalar>(init.small_radius));
  b->shape = std::make_unique<btCompoundShape>(false, 2);
  btTransform local;
  local.setIdentity();
  b->shape->addChildShape(local, b->big.get());  // child 0: big sphere, at the body origin
  local.setOrigin(btVector3(0, static_cast<btScalar>(-init.offset), 0));
  b->shape->addChildShape(local, b->small.get());  // child 1: small sphere, offset below

  const btScalar mass = static_cast<btScalar>(s.spec.balloons.mass);
  btVector3 inertia(0, 0, 0);
  b->shape->calculateLocalInertia(mass, inertia);
  btRigidBody::btRigidBodyConstructionInfo info(mass, nullptr, b->shape.get(), inertia);
  info.m_friction = static_cast<btScalar>(kBalloonFriction);
  info.m_restitution = balloon_restitution(s.spec);
  info.m_linearDamping = 0.0f;  // drag is a force, from forces.hpp
  info.m_angularDamping = static_cast<btScalar>(kBalloonAngularDamping);
  b->body = std::make_unique<btRigidBody>(info);
  // Start leaning along the string (knot toward the anchor), as a tethered balloon hangs.
  btTransform t;
  t.setIdentity();
  t.setOrigin(to_bt(init.position));
  const btVector3 along = to_bt(init.position - (house_base(s) + init.anchor));
  if (along.length() > btScalar(1e-6))
    t.setRotation(shortestArcQuat(btVector3(0, 1, 0), along.normalized()));
  b->body->setWorldTransform(t);
  b->body->setLinearVelocity(to_bt(init.velocity));
  if (s.tuning.sleeping) {
    b->body->setSleepingThresholds(static_cast<btScalar>(s.tuning.sleep_linear),
                                   static_cast<btScalar>(s.tuning.sleep_angular));
  } else {
    b->body->setActivationState(DISABLE_DEACTIVATION);
  }
  b->body->setUserIndex(kBalloonKind);
  b->body->setUserPointer(b.get());
  b->rope = make_rope(s, *b);
  if (s.tuning.default_filter) {
    // Bullet's default filter: everything collides with everything.
    s.world->addRigidBody(b->body.get());
    s.world->addSoftBody(b->rope.get());
  } else {
    s.world->addRigidBody(b->body.get(), kBalloonGroup, kGroundGroup | kHouseGroup | kBalloonGroup);
    s.world->addSoftBody(b->rope.get(), kClothGroup, 0);
  }
  if (s.tuning.tether_constraints) {
    const btScalar down = static_cast<btScalar>(init.offset + init.small_radius);
    const bool pulls = forces::lift_by_tethers(s.spec) && !s.spec.house.fixed;
    b->tether = std::make_unique<TetherConstraint>(
        *b->body, *s.house, pulls, static_cast<btScalar>(s.spec.house.size.y * 0.5), to_bt(init.anchor),
        btVector3(0, -down, 0), static_cast<btScalar>(init.string_length),
        static_cast<btScalar>(s.tuning.tether_erp));
    s.world->addConstraint(b->tether.get(), false);
  }
  s.balloons.push_back(std::move(b));
  s.wake_request = true;
}

void remove_balloon(Scene& s, size_t index) { remove_balloons(s, {index}); }

void release_last_attached(Scene& s) {
  for (size_t i = s.balloons.size(); i-- > 0;) {
    Balloon& b = *s.balloons[i];
    if (!b.attached) continue;
    b.attached = false;
    b.released_at = s.time;
    free_rope_start(s, b);
    if (b.tether) {
      s.world->removeConstraint(b.tether.get());
      b.tether.reset();
    }
    s.wake_request = true;
    return;
  }
}

void remove_balloons(Scene& s, const std::vector<size_t>& doomed) {
  if (doomed.empty()) return;
  if (s.pair_cache && (s.tuning.batch_removal || doomed.size() == s.balloons.size())) {
    // One pass over the pairs for the whole batch; Bullet then skips its two scans per object.
    std::unordered_set<const btBroadphaseProxy*> proxies;
    for (size_t i : doomed) {
      proxies.insert(s.balloons[i]->body->getBroadphaseHandle());
      proxies.insert(s.balloons[i]->rope->getBroadphaseHandle());
    }
    proxies.erase(nullptr);
    s.pair_cache->sweep(proxies, s.dispatcher.get());
  }
  std::vector<bool> gone(s.balloons.size(), false);
  for (size_t i : doomed) {
    Balloon& b = *s.balloons[i];
    if (b.tether) s.world->removeConstraint(b.tether.get());
    if (b.rope) s.world->removeSoftBody(b.rope.get());
    s.world->removeRigidBody(b.body.get());
    gone[i] = true;
  }
  size_t k = 0;
  for (size_t i = 0; i < s.balloons.size(); ++i)
    if (!gone[i]) s.balloons[k++] = std::move(s.balloons[i]);
  s.balloons.resize(k);
}

void remove_expired_balloons(Scene& s) {
  std::vector<size_t> doomed;
  for (size_t i = 0; i < s.balloons.size(); ++i) {
    const Balloon& b = *s.balloons[i];
    // A hair of tolerance so that "5 s later" in steps of dt is not one step late by rounding.
    if (!b.attached && s.time - b.released_at >= s.spec.balloons.free_lifetime - 1e-9)
      doomed.push_back(i);
  }
  remove_balloons(s, doomed);
}

void apply_balloon_forces(Scene& s, double dt) {
  const bool strings_pull =
      forces::lift_by_tethers(s.spec) && (s.spec.strings.mass > 0.0 || s.spec.strings.drag > 0.0);
  // The shaper (canopy.hold) pushes on the balloons from the shape, which is the house's: under
  // the tethers model the house takes the opposite of its sum, as on the custom backend, so the
  // shaper is internal to the flying house and canopy and does not fly the house (docs/canopy.md).
  const CanopyShape* shape = s.factory->canopy();
  const bool shaping = shape && s.spec.canopy.hold > 0.0;
  Vec3 hold_sum{0.0};
  for (size_t i = 0; i < s.balloons.size(); ++i) {
    Balloon* bp = s.balloons[i].get();
    btRigidBody& body = *bp->body;
    const Vec3 x = to_vec(body.getWorldTransform().getOrigin());
    const Vec3 v = to_vec(body.getLinearVelocity());
    // Buoyancy acts at the big sphere's centre, which is the body origin: no torque.
    Vec3 f = forces::balloon_buoyancy(s.spec, x.y, bp->init.radius) +
             forces::linear_drag(s.spec.balloons.drag, v, s.gusts.wind(s.spec.air.wind, x, s.time));
    // Under the tethers model a tied balloon also carries its string's weight and drag (at the
    // centre, as the custom solver takes it).
    if (strings_pull && bp->attached) f += forces::string_pull(s.spec, v);
    body.applyCentralForce(to_bt(f));
    if (shaping && bp->attached) {
      // The damper explicit, as Bullet integrates every force: at most half of what would stop
      // the balloon relative to the house in one tick, where the explicit sum stays smooth.
      const forces::CanopyPull pull = forces::canopy_pull(shape, s.spec.canopy.hold, s.spec.balloons.mass, house_base(s), x);
      const double damping = std::min(pull.damping, 0.5 * s.spec.balloons.mass / dt);
      const Vec3 hold = pull.spring - damping * (v - house_velocity(s));
      body.applyCentralForce(to_bt(hold));
      hold_sum += hold;
    }
  }
  if (shaping && forces::lift_by_tethers(s.spec) && !s.spec.house.fixed) {
    s.house->applyCentralForce(to_bt(-hold_sum));
    s.pull_impulse -= dt * hold_sum;  // what the canopy gave the house this tick, as the tethers'
  }
}

namespace {

double dot(const Vec3& a, const Vec3& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
double norm(const Vec3& a) { return std::sqrt(dot(a, a)); }
Vec3 cross(const Vec3& a, const Vec3& b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}

// The centre is within reach of the anchor: back onto the sphere, outward relative speed removed.
// Under the tethers model the house takes the removed momentum (pull: the house, else nullptr).
void hold_centre(const SceneSpec& spec, Balloon& b, const Vec3& anchor, const Vec3& anchor_v,
                 btRigidBody* pull, Vec3* pulled) {
  btTransform& t = b.body->getWorldTransform();
  const Vec3 d = to_vec(t.getOrigin()) - anchor;
  const double len = norm(d);
  const double reach = b.init.reach();
  if (len <= reach || len <= 0.0) return;
  const Vec3 u = d / len;
  t.setOrigin(to_bt(anchor + u * reach));
  const Vec3 v = to_vec(b.body->getLinearVelocity());
  const double vr = dot(v - anchor_v, u);
  if (vr <= 0.0) return;
  b.body->setLinearVelocity(to_bt(v - vr * u));
  // The string pulls at the knot, not at the centre: the same impulse's moment leans the
  // balloon along its string (and does nothing once it is aligned).
  const btVector3 arm = knot_position(b) - t.getOrigin();
  const btVector3 impulse = to_bt(-u * (vr * spec.balloons.mass));
  b.body->applyTorqueImpulse(arm.cross(impulse));
  if (pull) pull->applyCentralImpulse(-impulse);
  if (pull) *pulled -= to_vec(impulse);
}

// The knot is within string length (times 1 + tolerance) of the anchor: where a tilted balloon would
// carry it beyond,
// turn the balloon about its centre (toward the string, the least turn that does it) and remove
// the spin that tilts it further. Always possible once the centre is within reach.
void hold_knot(Balloon& b, const Vec3& anchor, double tolerance) {
  btTransform& t = b.body->getWorldTransform();
  const Vec3 cd = to_vec(t.getOrigin()) - anchor;
  const double dist = norm(cd);
  const double down = b.init.offset + b.init.small_radius;
  const double length = b.init.string_length * (1.0 + tolerance);
  if (dist <= 1e-9 || down <= 0.0) return;
  const Vec3 u = cd / dist;
  const Vec3 axis = to_vec(balloon_axis(b));
  // |c - down axis - anchor| <= length  <=>  u . axis >= min_cos
  const double min_cos = (dist * dist + down * down - length * length) / (2.0 * dist * down);
  const double cos_now = std::clamp(dot(u, axis), -1.0, 1.0);
  if (min_cos <= -1.0 || cos_now >= min_cos) return;
  Vec3 n = cross(axis, u);
  double nl = norm(n);
  if (nl < 1e-9) {  // upside down on the string's line: any horizontal-ish turn will do
    n = cross(axis, std::abs(axis.x) < 0.9 ? Vec3{1.0, 0.0, 0.0} : Vec3{0.0, 0.0, 1.0});
    nl = norm(n);
  }
  n /= nl;
  const double turn = std::acos(cos_now) - std::acos(std::clamp(min_cos, -1.0, 1.0));
  t.setRotation(btQuaternion(to_bt(n), static_cast<btScalar>(turn)) * t.getRotation());
  b.body->updateInertiaTensor();
  const Vec3 w = to_vec(b.body->getAngularVelocity());
  const double wn = dot(w, n);
  if (wn < 0.0) b.body->setAngularVelocity(to_bt(w - wn * n));
}

}  // namespace

void enforce_tethers(Scene& s) {
  const Vec3 house = house_base(s);
  const Vec3 house_v = house_velocity(s);
  btRigidBody* pull = forces::lift_by_tethers(s.spec) && !s.spec.house.fixed ? s.house.get() : nullptr;
  for (auto& bp : s.balloons) {
    if (!bp->attached) continue;
    const Vec3 anchor = house + bp->init.anchor;
    hold_centre(s.spec, *bp, anchor, house_v, pull, &s.pull_impulse);
    // With the string in the solver, turning the balloon after it would swing its small sphere
    // into the neighbours the solver had kept it from: only a gross miss is corrected.
    hold_knot(*bp, anchor, bp->tether ? kKnotTolerance : 0.0);
  }
}

void add_tether_pull(Scene& s) {
  if (!forces::lift_by_tethers(s.spec)) return;
  btVector3 sum(0, 0, 0);
  for (const auto& bp : s.balloons)
    if (bp->attached && bp->tether) sum += static_cast<const TetherConstraint&>(*bp->tether).house_impulse();
  s.pull_impulse += to_vec(sum);
}

void apply_balloon_materials(Scene& s) {
  const btScalar r = balloon_restitution(s.spec);
  for (auto& b : s.balloons) b->body->setRestitution(r);
}

}  // namespace lahaut::bullet
