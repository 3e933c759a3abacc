// Step statistics (string stretch, balloon overlaps, counts, kinetic energy) and the divergence
// check that stops the simulation with a message naming the part that blew up.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <utility>

#include "bullet_convert.hpp"
#include "bullet_scene.hpp"
#include "divergence.hpp"
#include "string_capsules.hpp"

namespace lahaut::bullet {

namespace {

// Empty when fine, else why.
std::string bad_state(const btVector3& x, const btVector3& v) {
  // Squared lengths first: this runs over every body and node every tick.
  if (x.length2() <= kMaxDistance * kMaxDistance && v.length2() <= kMaxSpeed * kMaxSpeed)
    return {};  // NaN compares false: falls through to the checks below
  if (!finite(x)) return "non-finite position";
  if (!finite(v)) return "non-finite velocity";
  char buf[64];
  if (x.length() > kMaxDistance) {
    std::snprintf(buf, sizeof buf, "position beyond %g", kMaxDistance);
    return buf;
  }
  if (v.length() > kMaxSpeed) {
    std::snprintf(buf, sizeof buf, "speed %.4g beyond %g", double(v.length()), kMaxSpeed);
    return buf;
  }
  return {};
}

// Marks the scene diverged: "part: why at t = ... s; the parameters". Returns true.
bool diverge(Scene& s, const std::string& part, const std::string& why) {
  const int substeps = std::max(1, s.spec.substeps);
  char at[48];
  std::snprintf(at, sizeof at, " at t = %.3f s; ", s.time);
  s.stats.diverged = true;
  s.stats.divergence =
      part + ": " + why + at + divergence_parameters(s.spec, s.h * substeps, substeps, part);
  return true;
}

template <class Part>
bool check_nodes(Scene& s, const btSoftBody& body, const Part& part) {
  for (int j = 0; j < body.m_nodes.size(); ++j) {
    const std::string why = bad_state(body.m_nodes[j].m_x, body.m_nodes[j].m_v);
    if (!why.empty()) return diverge(s, part() + " node " + std::to_string(j), why);
  }
  return false;
}

double node_energy(const btSoftBody& body, double particle_mass) {
  double e = 0.0;
  for (int j = 0; j < body.m_nodes.size(); ++j)
    e += 0.5 * particle_mass * body.m_nodes[j].m_v.length2();
  return e;
}

}  // namespace

bool check_divergence(Scene& s) {
  auto fail = [&](const std::string& part, const std::string& why) { return diverge(s, part, why); };
  std::string why =
      bad_state(s.house->getWorldTransform().getOrigin(), s.house->getLinearVelocity());
  if (!why.empty()) return fail("house", why);
  for (size_t i = 0; i < s.balloons.size(); ++i) {
    const Balloon& b = *s.balloons[i];
    auto part = [i] { return "balloon " + std::to_string(i); };  // only made on failure
    why = bad_state(b.body->getWorldTransform().getOrigin(), b.body->getLinearVelocity());
    if (!why.empty()) return fail(part(), why);
    const btVector3 w = b.body->getAngularVelocity();
    if (!(w.length2() <= kMaxSpeed * kMaxSpeed)) return fail(part(), "angular velocity out of bounds");
    if (check_nodes(s, *b.rope, [i] { return "string " + std::to_string(i); })) return true;
  }
  for (size_t i = 0; i < s.curtains.size(); ++i) {
    auto part = [i] { return "curtain " + std::to_string(i); };
    if (check_nodes(s, *s.curtains[i].cloth, part)) return true;
  }
  return false;
}

void watch_soundness(Scene& s) {
  if (s.stats.diverged) return;
  const btVector3 v = s.house->getLinearVelocity();
  double reach = 0.0;
  for (const auto& b : s.balloons) reach = std::max(reach, b->init.reach());
  const SoundnessWatch::Finding f =
      s.watch.check(s.spec, s.stats, static_cast<int>(s.balloons.size()), house_base(s), Vec3{v.x(), v.y(), v.z()}, reach);
  if (!f.part.empty()) diverge(s, f.part, f.why);
}

void compute_stats(Scene& s) {
  StepStats& st = s.stats;
  st.max_string_stretch = 0.0;
  st.max_penetration = 0.0;
  st.max_penetration_ratio = 0.0;
  st.max_string_penetration = rope_penetration(s);
  st.balloons_attached = 0;
  st.balloons_free = 0;
  st.strings_awake = 0;
  st.contacts = 0;

  const Vec3 house = house_base(s);
  int most_stretched = -1;
  double ke = 0.0;
  if (!s.spec.house.fixed) ke += 0.5 * s.spec.house.mass * s.house->getLinearVelocity().length2();
  for (const auto& bp : s.balloons) {
    const Balloon& b = *bp;
    if (b.attached) {
      ++st.balloons_attached;
      const Vec3 d = to_vec(knot_position(b)) - (house + b.init.anchor);
      const double len = std::sqrt(d.x * d.x + d.y * d.y + d.z * d.z);
      const double stretch = len / b.init.string_length - 1.0;
      if (stretch > st.max_string_stretch) {
        st.max_string_stretch = stretch;
        most_stretched = static_cast<int>(&bp - s.balloons.data());
      }
    } else {
      ++st.balloons_free;
    }
    if (b.rope->isActive()) ++st.strings_awake;
    const btRigidBody& body = *b.body;
    const btVector3 w = body.getAngularVelocity();
    const btVector3 inv_i = body.getInvInertiaDiagLocal();
    const btVector3 wl = w * body.getWorldTransform().getBasis();  // to body frame
    double rot = 0.0;
    for (int k = 0; k < 3; ++k)
      if (inv_i[k] > 0) rot += 0.5 * wl[k] * wl[k] / inv_i[k];
    ke += 0.5 * s.spec.balloons.mass * body.getLinearVelocity().length2() + rot;
    ke += node_energy(*b.rope, s.spec.strings.particle_mass);
  }
  for (const Curtain& c : s.curtains) ke += node_energy(*c.cloth, s.spec.curtains.particle_mass);
  st.kinetic_energy = ke;
  if (!st.diverged && !std::isfinite(ke)) diverge(s, "world", "kinetic energy non-finite");
  if (!st.diverged && st.max_string_stretch > kMaxStringStretch) {
    char why[64];
    std::snprintf(why, sizeof why, "stretched to %.3g times its length", st.max_string_stretch + 1.0);
    diverge(s, "string " + std::to_string(most_stretched), why);
  }

  // Overlaps of balloon spheres, from the current poses of the pairs the broadphase found close
  // (one manifold per child pair: gather the balloon pairs once each).
  std::vector<std::pair<const Balloon*, const Balloon*>> pairs;
  btDispatcher& dispatcher = *s.world->getDispatcher();
  for (int m = 0; m < dispatcher.getNumManifolds(); ++m) {
    const btPersistentManifold* mf = dispatcher.getManifoldByIndexInternal(m);
    const btCollisionObject* a = mf->getBody0();
    const btCollisionObject* b = mf->getBody1();
    if (a->getUserIndex() != kBalloonKind || b->getUserIndex() != kBalloonKind ||
        mf->getNumContacts() == 0)
      continue;
    const auto* ba = static_cast<const Balloon*>(a->getUserPointer());
    const auto* bb = static_cast<const Balloon*>(b->getUserPointer());
    pairs.emplace_back(std::min(ba, bb), std::max(ba, bb));
  }
  std::sort(pairs.begin(), pairs.end());
  pairs.erase(std::unique(pairs.begin(), pairs.end()), pairs.end());
  for (const auto& [a, b] : pairs) {
    const btVector3 ca[2] = {a->body->getWorldTransform().getOrigin(),
                             a->body->getWorldTransform().getOrigin() -
                                 balloon_axis(*a) * static_cast<btScalar>(a->init.offset)};
    const btVector3 cb[2] = {b->body->getWorldTransform().getOrigin(),
                             b->body->getWorldTransform().getOrigin() -
                                 balloon_axis(*b) * static_cast<btScalar>(b->init.offset)};
    const double ra[2] = {a->init.radius, a->init.small_radius};
    const double rb[2] = {b->init.radius, b->init.small_radius};
    for (int i = 0; i < 2; ++i) {
      for (int j = 0; j < 2; ++j) {
        const double depth = ra[i] + rb[j] - (ca[i] - cb[j]).length();
        if (depth <= 0.0) continue;
        ++st.contacts;
        st.max_penetration = std::max(st.max_penetration, depth);
        st.max_penetration_ratio =
            std::max(st.max_penetration_ratio, depth / std::min(ra[i], rb[j]));
      }
    }
  }
}

}  // namespace lahaut::bullet
