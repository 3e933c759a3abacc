// The ropes' collisions (strings.collide) and their measure (max_string_penetration) on the
// Bullet backend: the same capsules and the same push as the custom solver's
// (string_capsules.hpp), on the rope nodes, after every tick.
//
// Why not Bullet's own soft-body collision: a rope's nodes against rigid bodies (fCollision::
// SDF_RS) need a signed distance of the rigid shape, and btSparseSdf has none for the compound
// two-sphere balloons (btSparseSdf::DistanceToShape answers 0 for a shape that is not convex);
// with it on, the ropes kicked their balloons into overlaps of more than a radius and diverged
// at 2,000 balloons (bullet_ropes.cpp, make_rope). Between soft bodies Bullet collides faces
// (VF_SS) or clusters (CL_SS): a rope has no faces, and clusters are convex hulls of nodes. Node-only contacts would
// also let a segment pass through a balloon between two nodes (a 10-particle string of the film
// has segments up to 2.7 long against 0.28 radii); the capsules cannot. So Bullet keeps
// m_cfg.collisions = 0 and the nodes are projected here, between its ticks: the links' solve of
// the next tick starts from the pushed nodes, and the momentum the nodes took (at the string's
// physical mass, strings.mass: the drawn particle_mass weighs nothing on the balloon) goes to
// the balloon's body as an impulse.
#include <algorithm>
#include <vector>

#include "bullet_convert.hpp"
#include "bullet_scene.hpp"
#include "string_capsules.hpp"

namespace lahaut::bullet {

namespace {

constexpr int kSweeps = 4;

void index_balloons(const Scene& s, string_capsules::SphereIndex& index) {
  std::vector<string_capsules::Sphere> spheres;
  spheres.reserve(2 * s.balloons.size());
  for (size_t i = 0; i < s.balloons.size(); ++i) {
    const Balloon& b = *s.balloons[i];
    const btVector3 c = b.body->getWorldTransform().getOrigin();
    const Vec3 v = to_vec(b.body->getLinearVelocity());
    const int32_t owner = static_cast<int32_t>(i);
    spheres.push_back({to_vec(c), b.init.radius, owner, v});
    spheres.push_back({to_vec(c - balloon_axis(b) * static_cast<btScalar>(b.init.offset)), b.init.small_radius, owner, v});
  }
  index.build(spheres, s.spec.strings.radius);
}

void read_nodes(const btSoftBody& rope, std::vector<Vec3>& x, std::vector<Vec3>& v) {
  const int n = rope.m_nodes.size();
  x.resize(n), v.resize(n);
  for (int k = 0; k < n; ++k) x[k] = to_vec(rope.m_nodes[k].m_x), v[k] = to_vec(rope.m_nodes[k].m_v);
}

}  // namespace

double rope_penetration(Scene& s) {
  string_capsules::RollingMeasure& m = s.string_measure;
  if (!m.begin(string_capsules::collide_of(s.spec.strings), s.stats_steps++, static_cast<int>(s.balloons.size())))
    return m.end();
  string_capsules::SphereIndex index;
  index_balloons(s, index);
  std::vector<Vec3> x, v;
  for (size_t i = 0; i < s.balloons.size(); ++i) {
    if (!m.due(static_cast<int>(i))) continue;
    read_nodes(*s.balloons[i]->rope, x, v);
    m.add(string_capsules::polyline_penetration(index, x.data(), static_cast<int>(x.size()),
                                                static_cast<int32_t>(i), s.spec.strings.radius));
  }
  return m.end();
}

void collide_ropes(Scene& s) {
  const string_capsules::Collide mode = string_capsules::collide_of(s.spec.strings);
  if (mode == string_capsules::Collide::kNone || s.balloons.empty()) return;
  string_capsules::SphereIndex index;
  index_balloons(s, index);
  const double r = s.spec.strings.radius;
  const size_t nb = s.balloons.size();
  std::vector<Vec3> reaction(nb, Vec3{0.0});
  std::vector<std::vector<Vec3>> xs(nb), vs(nb);
  std::vector<std::vector<double>> ws(nb);
  std::vector<uint8_t> moved(nb, 0);
  for (size_t i = 0; i < nb; ++i) {
    const btSoftBody& rope = *s.balloons[i]->rope;
    read_nodes(rope, xs[i], vs[i]);
    const int n = static_cast<int>(xs[i].size());
    ws[i].resize(n);
    for (int k = 0; k < n; ++k) ws[i][k] = rope.m_nodes[k].m_im > 0 ? 1.0 : 0.0;  // pinned ends: 0
    const double particle_mass = s.spec.strings.mass / std::max(1, n);
    const auto pr = string_capsules::push_polyline(index, xs[i].data(), vs[i].data(), ws[i].data(), n,
                                                   static_cast<int32_t>(i), r, kSweeps, particle_mass, reaction);
    const int boxed = string_capsules::push_out_of_box(xs[i].data(), vs[i].data(), ws[i].data(), n,
                                                       house_base(s), s.spec.house.size, house_velocity(s), r);
    moved[i] = pr.contacts > 0 || boxed > 0;
  }
  if (mode == string_capsules::Collide::kAll) {
    // Every pair of ropes whose bounding boxes (inflated by 2r) overlap, swept along x.
    struct Box {
      Vec3 lo, hi;
      size_t i;
    };
    std::vector<Box> boxes;
    for (size_t i = 0; i < nb; ++i) {
      Box b{xs[i][0], xs[i][0], i};
      for (const Vec3& p : xs[i]) b.lo = glm::min(b.lo, p), b.hi = glm::max(b.hi, p);
      b.lo -= Vec3{r}, b.hi += Vec3{r};
      boxes.push_back(b);
    }
    std::sort(boxes.begin(), boxes.end(), [](const Box& a, const Box& b) {
      return a.lo.x < b.lo.x || (a.lo.x == b.lo.x && a.i < b.i);
    });
    for (size_t p = 0; p < boxes.size(); ++p)
      for (size_t q = p + 1; q < boxes.size() && boxes[q].lo.x <= boxes[p].hi.x; ++q) {
        const Box &a = boxes[p], &b = boxes[q];
        if (a.hi.y < b.lo.y || b.hi.y < a.lo.y || a.hi.z < b.lo.z || b.hi.z < a.lo.z) continue;
        if (string_capsules::push_polylines_apart(xs[a.i].data(), ws[a.i].data(), static_cast<int>(xs[a.i].size()),
                                                  xs[b.i].data(), ws[b.i].data(), static_cast<int>(xs[b.i].size()), r) > 0)
          moved[a.i] = moved[b.i] = 1;
      }
  }
  for (size_t i = 0; i < nb; ++i) {
    Balloon& b = *s.balloons[i];
    if (moved[i]) {
      btSoftBody& rope = *b.rope;
      for (int k = 0; k < rope.m_nodes.size(); ++k) {
        rope.m_nodes[k].m_x = to_bt(xs[i][k]);
        rope.m_nodes[k].m_v = to_bt(vs[i][k]);
      }
      rope.activate(true);
    }
    const Vec3& j = reaction[i];
    if (s.spec.strings.mass > 0.0 && (j.x != 0.0 || j.y != 0.0 || j.z != 0.0)) {
      b.body->activate(true);
      b.body->applyCentralImpulse(to_bt(j));
    }
  }
}

}  // namespace lahaut::bullet
