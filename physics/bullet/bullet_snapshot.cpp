// What BulletBackend shows of its world: the snapshot read by the renderer and the tools, and
// the state hash over the exact bits of every position and velocity.
#include <cmath>

#include "bullet_convert.hpp"
#include "bullet_scene.hpp"
#include "state_hash.hpp"

namespace lahaut::bullet {

namespace {

// A diverged world stops stepping but may still be drawn: never hand out NaN or infinity.
float safe(double v) { return std::isfinite(v) ? static_cast<float>(v) : 0.0f; }
glm::vec3 safe(const btVector3& v) { return {safe(v.x()), safe(v.y()), safe(v.z())}; }
glm::vec3 safe(const Vec3& v) { return {safe(v.x), safe(v.y), safe(v.z)}; }

void add(StateHasher& h, const btVector3& v) {
  h.add(v.x());  // not the padding fourth float
  h.add(v.y());
  h.add(v.z());
}

void add_nodes(StateHasher& h, const btSoftBody& body) {
  h.add(body.m_nodes.size());
  for (int i = 0; i < body.m_nodes.size(); ++i) {
    add(h, body.m_nodes[i].m_x);
    add(h, body.m_nodes[i].m_v);
  }
}

}  // namespace

void fill_snapshot(const Scene& s, WorldSnapshot& out) {
  out.clear();
  out.time = s.time;
  out.house_position = safe(house_base(s));
  out.house_velocity = safe(s.house->getLinearVelocity());
  out.house_size = safe(s.spec.house.size);
  out.thrust = safe(s.thrust);
  out.balloons.reserve(s.balloons.size());
  for (const auto& bp : s.balloons) {
    const Balloon& b = *bp;
    const btTransform& t = b.body->getWorldTransform();
    const btQuaternion q = t.getRotation();
    BalloonView v{};
    v.position = safe(t.getOrigin());
    glm::quat o(safe(q.w()), safe(q.x()), safe(q.y()), safe(q.z()));
    const float len = std::sqrt(o.w * o.w + o.x * o.x + o.y * o.y + o.z * o.z);
    v.orientation = len > 0.0f ? o / len : glm::quat(1.0f, 0.0f, 0.0f, 0.0f);
    v.radius = static_cast<float>(b.init.radius);
    v.small_radius = static_cast<float>(b.init.small_radius);
    v.offset = static_cast<float>(b.init.offset);
    v.color = safe(b.init.color);
    v.attached = b.attached;
    v.velocity = safe(b.body->getLinearVelocity());
    out.balloons.push_back(v);
    for (int i = 0; i < b.rope->m_nodes.size(); ++i)
      out.string_points.push_back(safe(b.rope->m_nodes[i].m_x));
    out.string_offsets.push_back(static_cast<uint32_t>(out.string_points.size()));
  }
  const int rows = std::max(2, s.spec.curtains.rows), cols = std::max(2, s.spec.curtains.cols);
  for (const Curtain& c : s.curtains) {
    CurtainView view;
    view.rows = rows;
    view.cols = cols;
    view.points.reserve(static_cast<size_t>(rows) * cols);
    for (int i = 0; i < c.cloth->m_nodes.size(); ++i)
      view.points.push_back(safe(c.cloth->m_nodes[i].m_x));
    out.curtains.push_back(std::move(view));
  }
}

uint64_t hash_state(const Scene& s) {
  StateHasher h;
  h.add(s.balloons.size());
  h.add(s.curtains.size());
  add(h, s.house->getWorldTransform().getOrigin());
  add(h, s.house->getLinearVelocity());
  for (const auto& bp : s.balloons) {
    const Balloon& b = *bp;
    h.add(b.attached);
    const btTransform& t = b.body->getWorldTransform();
    add(h, t.getOrigin());
    const btQuaternion q = t.getRotation();
    h.add(q.x());
    h.add(q.y());
    h.add(q.z());
    h.add(q.w());
    add(h, b.body->getLinearVelocity());
    add(h, b.body->getAngularVelocity());
    add_nodes(h, *b.rope);
  }
  for (const Curtain& c : s.curtains) add_nodes(h, *c.cloth);
  return h.value();
}

}  // namespace lahaut::bullet
