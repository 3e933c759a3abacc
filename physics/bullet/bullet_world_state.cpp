// BulletBackend::export_state / build_from: the hot swap's side of the Bullet backend. A world is
// built from a state as build() builds one at t = 0 (the same world, ground, house, balloon
// bodies, tethers, ropes and curtains, so the same materials and rest lengths), but each body and
// node is put where the state has it, with its velocity, and the balloons the state has free are
// released as release_last_attached does. What Bullet keeps beyond the state (contact manifolds
// and their warm-start impulses, the broadphase's pairs) starts empty, as after build().
#include <algorithm>

#include "bullet_backend.hpp"
#include "bullet_convert.hpp"
#include "bullet_scene.hpp"

namespace lahaut {
namespace bullet {
namespace {

btQuaternion to_bt_quat(const glm::dquat& q) {
  return btQuaternion(static_cast<btScalar>(q.x), static_cast<btScalar>(q.y),
                      static_cast<btScalar>(q.z), static_cast<btScalar>(q.w));
}
glm::dquat to_dquat(const btQuaternion& q) { return glm::dquat(q.w(), q.x(), q.y(), q.z()); }

void place_body(btRigidBody& body, const btVector3& origin, const btQuaternion* rotation) {
  btTransform t = body.getWorldTransform();
  t.setOrigin(origin);
  if (rotation) t.setRotation(*rotation);
  body.setWorldTransform(t);
  body.setInterpolationWorldTransform(t);
  body.updateInertiaTensor();
}

void place_house(Scene& s, const WorldState& state) {
  if (s.spec.house.fixed) return;  // a static box where the scene puts it, as the state has it too
  place_body(*s.house, to_bt(state.house_position + Vec3{0.0, s.spec.house.size.y * 0.5, 0.0}),
             nullptr);
  s.house->setLinearVelocity(to_bt(state.house_velocity));
  s.house->setInterpolationLinearVelocity(to_bt(state.house_velocity));
  s.world->updateSingleAabb(s.house.get());
}

void set_nodes(btSoftBody& body, const Vec3* x, const Vec3* v, size_t count) {
  for (size_t k = 0; k < count && k < static_cast<size_t>(body.m_nodes.size()); ++k) {
    btSoftBody::Node& node = body.m_nodes[static_cast<int>(k)];
    node.m_x = node.m_q = to_bt(x[k]);
    node.m_v = to_bt(v[k]);
    node.m_f.setZero();
  }
}

void place_balloon(Scene& s, Balloon& b, const WorldState& state, size_t i) {
  const BalloonState& from = state.balloons[i];
  const btQuaternion q = to_bt_quat(glm::normalize(from.orientation));
  place_body(*b.body, to_bt(from.position), &q);
  b.body->setLinearVelocity(to_bt(from.velocity));
  b.body->setAngularVelocity(to_bt(from.angular_velocity));
  s.world->updateSingleAabb(b.body.get());
  std::vector<Vec3> x, v;
  state.string_of(i, b.rope->m_nodes.size(), x, v);
  set_nodes(*b.rope, x.data(), v.data(), x.size());
  if (from.attached) return;
  b.attached = false;  // as release_last_attached
  b.released_at = state.time - from.free_age;
  free_rope_start(s, b);
  if (b.tether) {
    s.world->removeConstraint(b.tether.get());
    b.tether.reset();
  }
}

void place_curtains(Scene& s, const WorldState& state) {
  const int rows = std::max(2, s.spec.curtains.rows), cols = std::max(2, s.spec.curtains.cols);
  if (state.curtain_rows != rows || state.curtain_cols != cols) return;  // another grid: as hung
  const size_t per = static_cast<size_t>(rows) * cols;
  for (size_t c = 0; c < s.curtains.size() && c < static_cast<size_t>(state.curtain_count); ++c)
    set_nodes(*s.curtains[c].cloth, state.curtain_x.data() + c * per, state.curtain_v.data() + c * per,
              per);
}

}  // namespace
}  // namespace bullet

WorldState BulletBackend::export_state() const {
  WorldState w;
  if (!scene_) return w;
  const bullet::Scene& s = *scene_;
  w.time = s.time;
  w.steps = steps_;
  w.house_position = bullet::house_base(s);
  w.house_velocity = bullet::house_velocity(s);
  w.thrust = s.thrust;
  w.spawn_rng = s.factory->rng_state();
  w.string_points = std::max(2, s.spec.strings.particles);
  for (const auto& bp : s.balloons) {
    const bullet::Balloon& b = *bp;
    BalloonState o;
    o.position = bullet::to_vec(b.body->getWorldTransform().getOrigin());
    o.velocity = bullet::to_vec(b.body->getLinearVelocity());
    o.angular_velocity = bullet::to_vec(b.body->getAngularVelocity());
    o.orientation = bullet::to_dquat(b.body->getWorldTransform().getRotation());
    o.attached = b.attached;
    o.free_age = b.attached ? 0.0 : s.time - b.released_at;
    o.anchor = b.init.anchor, o.color = b.init.color;
    o.radius = b.init.radius, o.small_radius = b.init.small_radius;
    o.offset = b.init.offset, o.string_length = b.init.string_length;
    w.balloons.push_back(o);
    const btSoftBody& rope = *b.rope;
    for (int k = 0; k < w.string_points; ++k) {
      const int at = std::min(k, rope.m_nodes.size() - 1);
      w.string_x.push_back(bullet::to_vec(rope.m_nodes[at].m_x));
      w.string_v.push_back(bullet::to_vec(rope.m_nodes[at].m_v));
    }
  }
  w.curtain_count = static_cast<int>(s.curtains.size());
  w.curtain_rows = std::max(2, s.spec.curtains.rows);
  w.curtain_cols = std::max(2, s.spec.curtains.cols);
  for (const bullet::Curtain& c : s.curtains)
    for (int k = 0; k < c.cloth->m_nodes.size(); ++k) {
      w.curtain_x.push_back(bullet::to_vec(c.cloth->m_nodes[k].m_x));
      w.curtain_v.push_back(bullet::to_vec(c.cloth->m_nodes[k].m_v));
    }
  return w;
}

void BulletBackend::build_from(const SceneSpec& spec, const WorldState& state) {
  if (!state.consistent()) throw StateError("world state malformed: its arrays disagree with its counts");
  auto s = new_scene(spec);
  s->factory->set_rng_state(state.spawn_rng);  // new_scene draws nothing from it
  bullet::place_house(*s, state);
  for (size_t i = 0; i < state.balloons.size(); ++i) {
    const BalloonState& b = state.balloons[i];
    bullet::add_balloon(*s, BalloonInit{b.position, b.velocity, b.anchor, b.radius, b.small_radius,
                                        b.offset, b.string_length, b.color});
    bullet::place_balloon(*s, *s->balloons.back(), state, i);
  }
  bullet::create_curtains(*s);  // hung at the house where it is now: the same rest lengths
  bullet::place_curtains(*s, state);
  s->time = state.time;
  s->thrust = state.thrust;
  bullet::compute_stats(*s);
  scene_ = std::move(s);
  steps_ = state.steps;
  log_.start(spec, state);
}

}  // namespace lahaut
