// Strings: one Bullet rope (soft body, a chain of links) per balloon, from the anchor to the knot.
// Both ends are pinned kinematically (inverse mass 0, placed every tick after the rigid bodies
// moved), so a string follows the house and the balloon without pushing either: Bullet's
// appendAnchor scales the node's and the body's corrections by the same influence, so any anchor
// that moves the node also hands the string's weight and drag to the body.
#include <BulletSoftBody/btSoftBodyHelpers.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "bullet_convert.hpp"
#include "bullet_materials.hpp"
#include "bullet_scene.hpp"
#include "forces.hpp"

namespace lahaut::bullet {

namespace {

int rope_iterations(const Scene& s) { return std::max(1, s.tuning.rope_iterations); }

// A path of exactly `length` from a to b: straight when taut, else a V hanging below the chord.
std::vector<Vec3> rope_path(const Vec3& a, const Vec3& b, double length, int n) {
  const Vec3 chord = b - a;
  const double d = std::sqrt(chord.x * chord.x + chord.y * chord.y + chord.z * chord.z);
  std::vector<Vec3> out(n);
  if (d <= 1e-9) {  // both ends at one point: hang straight down
    for (int i = 0; i < n; ++i) out[i] = a - Vec3{0.0, length * i / (n - 1), 0.0};
    return out;
  }
  if (d >= length) {
    for (int i = 0; i < n; ++i) out[i] = a + chord * (static_cast<double>(i) / (n - 1));
    return out;
  }
  const Vec3 u = chord / d;
  Vec3 down = Vec3{0.0, -1.0, 0.0} - u * (-u.y);  // -y without its component along the chord
  double dl = std::sqrt(down.x * down.x + down.y * down.y + down.z * down.z);
  if (dl < 1e-6) {
    down = Vec3{1.0, 0.0, 0.0} - u * u.x;
    dl = std::sqrt(down.x * down.x + down.y * down.y + down.z * down.z);
  }
  down /= dl;
  const double sag = std::sqrt(std::max(0.0, 0.25 * length * length - 0.25 * d * d));
  const Vec3 low = a + chord * 0.5 + down * sag;
  for (int i = 0; i < n; ++i) {
    const double s = length * i / (n - 1);  // arc length along a -> low -> b
    const double half = 0.5 * length;
    out[i] = s <= half ? a + (low - a) * (s / half) : low + (b - low) * ((s - half) / half);
  }
  return out;
}

}  // namespace

void apply_rope_material(const Scene& s, btSoftBody& rope) {
  const StringSpec& st = s.spec.strings;
  rope.m_materials[0]->m_kLST =
      static_cast<btScalar>(pbd_stiffness(st.stiffness, st.particle_mass, s.h, rope_iterations(s)));
  rope.m_cfg.kDP = static_cast<btScalar>(pbd_damping(st.damping, s.h));
  rope.updateLinkConstants();  // not updateConstants: that would reset the rest lengths
}

std::unique_ptr<btSoftBody> make_rope(Scene& s, const Balloon& b) {
  const StringSpec& st = s.spec.strings;
  const int n = std::max(2, st.particles);
  const Vec3 anchor = house_base(s) + b.init.anchor;
  const Vec3 knot = to_vec(knot_position(b));
  const double length = b.init.string_length;

  // Laid out straight at full length first, so that every link's rest length is length/(n-1).
  Vec3 dir = knot - anchor;
  const double dl = std::sqrt(dir.x * dir.x + dir.y * dir.y + dir.z * dir.z);
  dir = dl > 1e-9 ? dir / dl : Vec3{0.0, 1.0, 0.0};
  std::unique_ptr<btSoftBody> rope(btSoftBodyHelpers::CreateRope(
      s.world->getWorldInfo(), to_bt(anchor), to_bt(anchor + dir * length), n - 2, 0));
  const btScalar im = static_cast<btScalar>(1.0 / std::max(1e-9, st.particle_mass));
  for (int i = 0; i < n; ++i) rope->m_nodes[i].m_im = im;
  rope->m_nodes[0].m_im = 0;
  rope->m_nodes[n - 1].m_im = 0;
  rope->m_cfg.piterations = rope_iterations(s);
  rope->m_cfg.viterations = 0;
  rope->m_cfg.diterations = 0;
  // No contacts, no self collision (and, tuned, an empty filter mask). Bullet's default, nodes
  // against rigid bodies (SDF_RS), is not usable here even for the plain reference: a sparse SDF
  // has no distance for the compound balloons, and the strings kicked their own and their
  // neighbours' balloons into overlaps of more than a radius (up to 176% at 300 balloons) until,
  // at 2,000, the world diverged. strings.collide projects the nodes out of the balloons between
  // ticks instead (bullet_rope_collisions.cpp).
  rope->m_cfg.collisions = 0;
  rope->m_materials[0]->m_kLST = 1;
  rope->updateConstants();
  rope->m_bUpdateRtCst = false;
  apply_rope_material(s, *rope);

  // Then hung between the anchor and the knot.
  const std::vector<Vec3> path = rope_path(anchor, knot, length, n);
  const btVector3 v = b.body->getLinearVelocity();
  for (int i = 0; i < n; ++i) {
    btSoftBody::Node& node = rope->m_nodes[i];
    node.m_x = node.m_q = to_bt(path[i]);
    node.m_v = i == 0 ? to_bt(house_velocity(s)) : v * (static_cast<btScalar>(i) / (n - 1));
    node.m_f.setZero();
  }
  // With sleeping, update_sleep sends a rope to sleep with its balloon (Bullet never does: it
  // only puts to sleep islands in which nothing is ACTIVE_TAG).
  rope->setActivationState(s.tuning.sleeping ? ACTIVE_TAG : DISABLE_DEACTIVATION);
  return rope;
}

void free_rope_start(Scene& s, Balloon& b) {
  b.rope->m_nodes[0].m_im =
      static_cast<btScalar>(1.0 / std::max(1e-9, s.spec.strings.particle_mass));
  b.rope->updateLinkConstants();
}

void pin_ropes(Scene& s) {
  const btVector3 house = to_bt(house_base(s));
  const btVector3 house_v = to_bt(house_velocity(s));
  for (auto& bp : s.balloons) {
    Balloon& b = *bp;
    btSoftBody& rope = *b.rope;
    if (b.attached) {
      btSoftBody::Node& first = rope.m_nodes[0];
      first.m_x = house + to_bt(b.init.anchor);
      first.m_v = house_v;
    }
    btSoftBody::Node& last = rope.m_nodes[rope.m_nodes.size() - 1];
    last.m_x = knot_position(b);
    last.m_v = b.body->getVelocityInLocalPoint(last.m_x - b.body->getWorldTransform().getOrigin());
  }
}

}  // namespace lahaut::bullet
