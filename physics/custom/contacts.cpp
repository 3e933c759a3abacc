// Balloon-balloon contacts: the candidate list, velocity impulses, position projection, overlap
// measurement.
#include "custom/contacts.hpp"

#include <algorithm>
#include <cmath>

namespace lahaut::custom {
namespace {

inline double dot(const Vec3& a, const Vec3& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }

// Centre of sphere K (0 big, 1 small) of slot s.
template <int K>
inline Vec3 centre(const Vec3* p, const Vec3* ls, int s) {
  if constexpr (K == 0)
    return p[s];
  else
    return p[s] + ls[s];
}

// The kernels are written without data-dependent branches where they can be: whether a pair
// touches, overlaps or approaches is close to a coin toss in a packed canopy, and mispredicted
// branches cost more than the arithmetic they would skip. A pair that does not qualify gets a
// zero impulse or correction.
template <int KA, int KB>
inline void velocity(const ContactList::Pair& q, const Vec3* p, Vec3* v, const Vec3* ls, double k) {
  const Vec3 d = centre<KB>(p, ls, q.b) - centre<KA>(p, ls, q.a);
  const double d2 = dot(d, d);
  const double dvn = dot(v[q.b] - v[q.a], d);
  // Touching and approaching (and not coincident, where the normal is undefined).
  if (!((d2 < q.touch * q.touch) & (d2 > 1e-24) & (dvn < 0.0))) return;
  // Equal masses: each gets half of -(1 + e) vn. The normal relative speed goes from -|vn| to
  // e |vn|, so kinetic energy cannot grow for e <= 1, and the impulses cancel (momentum kept).
  const Vec3 j = (k * dvn / d2) * d;
  v[q.a] += j;
  v[q.b] -= j;
}

template <int KA, int KB>
void velocities(const std::vector<ContactList::Pair>& pairs, const ContactList::Indices* touching,
                const Vec3* p, Vec3* v, const Vec3* ls, double restitution) {
  const double k = 0.5 * (1.0 + restitution);
  if (touching) {
    for (uint32_t i : *touching) velocity<KA, KB>(pairs[i], p, v, ls, k);
    return;
  }
  for (const ContactList::Pair& q : pairs) velocity<KA, KB>(q, p, v, ls, k);
}

// One pair's projection. `d2_out` gets the squared distance it found.
//
// A shallow overlap (deeper than 10% of the contact distance is rare after the first steps) is
// projected with the first-order distance, rr - |d| ~ (rr^2 - |d|^2) / (2 rr), and the normal
// d / rr: no square root or division on the common path. It slightly under-corrects (by about
// 1.5 times the relative depth: 1.5% at a 1% overlap), which the next sweep takes up; and the
// velocity it takes away is along the exact normal and never more than the exact approach, so
// it adds no energy either. Deep overlaps get the exact distance.
template <int KA, int KB>
inline void project(const ContactList::Pair& q, Vec3* p, Vec3* v, const Vec3* ls,
                    const uint8_t* tethered, double inv_h, double& d2_out, bool& deep) {
  Vec3 d = centre<KB>(p, ls, q.b) - centre<KA>(p, ls, q.a);
  const double rr = q.rr;
  double d2 = dot(d, d);
  d2_out = d2;
  deep |= d2 < ContactList::kDeepShell * rr * rr;
  if (d2 >= rr * rr) return;
  double depth, scale;  // the correction is depth along d * scale (a unit normal, or nearly)
  if (d2 > 0.81 * rr * rr) {
    const double inv_rr = 1.0 / rr;  // hoisted by the compiler: rr is the pair's constant
    depth = 0.5 * (rr * rr - d2) * inv_rr;
    scale = inv_rr;
  } else {
    if (d2 < 1e-24) d = Vec3{0.0, 1e-12, 0.0}, d2 = 1e-24;  // coincident: any direction, pick up
    const double dist = std::sqrt(d2);
    depth = rr - dist;
    scale = 1.0 / dist;
  }
  const Vec3 nrm = d * scale;
  const Vec3 half = (0.5 * depth) * nrm;
  p[q.a] -= half;
  p[q.b] += half;
  // Where one of the two is tethered, the approach that made the overlap goes too, inelastic at
  // most (the normal relative speed goes from -|vn| toward 0, never past it). Between two free
  // balloons the velocity sweep alone answers: pushed apart to touching exactly, the next
  // sweep sees them touch, and their collision keeps its restitution.
  const double vn = dot(v[q.b] - v[q.a], nrm);
  const double tied = (tethered[q.a] | tethered[q.b]) ? 0.5 : 0.0;
  const Vec3 j = (tied * std::min(depth * inv_h, std::max(-vn, 0.0))) * nrm;
  v[q.a] -= j;
  v[q.b] += j;
}

// The first sweep of a substep goes over every candidate and notes those within kNearShell of
// touching; the later sweeps of the substep go over those only.
template <int KA, int KB>
void positions(const std::vector<ContactList::Pair>& pairs, ContactList::Indices& near, bool first,
               Vec3* p, Vec3* v, const Vec3* ls, const uint8_t* tethered, double inv_h, bool& deep) {
  double d2;
  if (!first) {
    for (uint32_t i : near) project<KA, KB>(pairs[i], p, v, ls, tethered, inv_h, d2, deep);
    return;
  }
  constexpr double shell = (1.0 + ContactList::kNearShell) * (1.0 + ContactList::kNearShell);
  uint32_t* out = near.room(pairs.size());
  size_t count = 0;
  for (size_t i = 0; i < pairs.size(); ++i) {
    const ContactList::Pair& q = pairs[i];
    project<KA, KB>(q, p, v, ls, tethered, inv_h, d2, deep);
    out[count] = static_cast<uint32_t>(i);
    count += d2 < shell * q.rr * q.rr;
  }
  near.count = static_cast<uint32_t>(count);
}

template <int KA, int KB>
void measure_part(const std::vector<ContactList::Pair>& pairs, const Vec3* p, const Vec3* ls,
                  const double* ra, const double* rb, ContactMeasure& out,
                  ContactList::Indices& touching) {
  // Locals, not `out`: the compiler would otherwise store the count on every pair.
  int contacts = 0;
  double depth_max = out.max_penetration, ratio_max = out.max_penetration_ratio;
  uint32_t* t = touching.room(pairs.size());
  for (size_t i = 0; i < pairs.size(); ++i) {
    const ContactList::Pair& q = pairs[i];
    const Vec3 d = centre<KB>(p, ls, q.b) - centre<KA>(p, ls, q.a);
    const double d2 = dot(d, d);
    // The velocity sweep's test, exactly: strictly closer than touch.
    t[contacts] = static_cast<uint32_t>(i);
    contacts += d2 < q.touch * q.touch;
    if (d2 >= q.rr * q.rr) continue;
    const double depth = q.rr - std::sqrt(d2);
    depth_max = std::max(depth_max, depth);
    ratio_max = std::max(ratio_max, depth / std::min(ra[q.a], rb[q.b]));
  }
  touching.count = static_cast<uint32_t>(contacts);
  out.contacts += contacts;
  out.max_penetration = depth_max;
  out.max_penetration_ratio = ratio_max;
}

}  // namespace

int ContactList::size() const {
  size_t n = 0;
  for (const Group& g : groups_)
    for (const auto& part : g.parts) n += part.size();
  return static_cast<int>(n);
}

void ContactList::clear() {
  for (Group& g : groups_) {
    for (auto& part : g.parts) part.clear();
    g.touching_valid = false;
  }
}

void ContactList::build(int slots, const Vec3* p, const Vec3* ls, const double* big,
                        const double* small, double margin) {
  const size_t ns = 2 * static_cast<size_t>(slots);
  centres_.resize(ns);
  radii_.resize(ns);
  for (int s = 0; s < slots; ++s) {
    centres_[2 * s] = p[s];
    centres_[2 * s + 1] = p[s] + ls[s];
    radii_[2 * s] = big[s];
    radii_[2 * s + 1] = small[s];
  }
  grid_.find_pairs(centres_, radii_, margin, found_);
  assign(slots, slots / 2, found_, big, small);
}

void ContactList::assign(int slots, int split, const std::vector<SpherePair>& found,
                         const double* big, const double* small) {
  // Counting sort by group and part, then by first slot: a sweep of a part walks the slots in
  // their (spatial) order.
  const size_t lists = static_cast<size_t>(kGroups) * 4;
  // Buffers grow with headroom (and never shrink), so that a list a little longer than the last
  // one does not allocate: the step loop allocates nothing once the canopy has settled.
  auto room = [](auto& v, size_t n) {
    if (v.capacity() < n) v.reserve(n + n / 4);
  };
  room(count_, lists * slots + 1);
  count_.assign(lists * slots + 1, 0);
  auto key = [&](const SpherePair& q) {
    const int sa = q.a >> 1, sb = q.b >> 1;  // sa < sb
    const int g = sb < split ? 0 : sa >= split ? 1 : 2;
    return (static_cast<size_t>(g) * 4 + (q.a & 1) * 2 + (q.b & 1)) * slots + sa;
  };
  for (const SpherePair& q : found)
    if ((q.a >> 1) != (q.b >> 1)) ++count_[key(q) + 1];  // a balloon's own spheres overlap by design
  for (size_t k = 0; k + 1 < count_.size(); ++k) count_[k + 1] += count_[k];
  std::array<size_t, kGroups * 4 + 1> start{};
  for (size_t k = 0; k <= lists; ++k) start[k] = count_[k * slots];
  room(sorted_, start[lists]);
  sorted_.resize(start[lists]);
  for (const SpherePair& q : found) {
    if ((q.a >> 1) == (q.b >> 1)) continue;
    const double ra = (q.a & 1) ? small[q.a >> 1] : big[q.a >> 1];
    const double rb = (q.b & 1) ? small[q.b >> 1] : big[q.b >> 1];
    sorted_[count_[key(q)]++] = {q.a >> 1, q.b >> 1, ra + rb, ra + rb + kTouchTolerance * std::min(ra, rb)};
  }
  for (int g = 0; g < kGroups; ++g) {
    groups_[g].touching_valid = false;
    for (int k = 0; k < 4; ++k) {
      const size_t l = static_cast<size_t>(g) * 4 + k;
      room(groups_[g].parts[k], start[l + 1] - start[l]);
      groups_[g].parts[k].assign(sorted_.begin() + start[l], sorted_.begin() + start[l + 1]);
    }
  }
}

void ContactList::solve_velocities(int group, Vec3* p, Vec3* v, const Vec3* ls,
                                   double restitution) const {
  const Group& g = groups_[group];
  auto t = [&](int k) { return g.touching_valid ? &g.touching[k] : nullptr; };
  velocities<0, 0>(g.parts[0], t(0), p, v, ls, restitution);
  velocities<0, 1>(g.parts[1], t(1), p, v, ls, restitution);
  velocities<1, 0>(g.parts[2], t(2), p, v, ls, restitution);
  velocities<1, 1>(g.parts[3], t(3), p, v, ls, restitution);
}

bool ContactList::project_positions(int group, Vec3* p, Vec3* v, const Vec3* ls,
                                    const uint8_t* tethered, double h, bool first) const {
  const Group& g = groups_[group];
  g.touching_valid = false;
  const double inv_h = h > 0.0 ? 1.0 / h : 0.0;
  bool deep = false;
  positions<0, 0>(g.parts[0], g.near[0], first, p, v, ls, tethered, inv_h, deep);
  positions<0, 1>(g.parts[1], g.near[1], first, p, v, ls, tethered, inv_h, deep);
  positions<1, 0>(g.parts[2], g.near[2], first, p, v, ls, tethered, inv_h, deep);
  positions<1, 1>(g.parts[3], g.near[3], first, p, v, ls, tethered, inv_h, deep);
  return deep;
}

ContactMeasure ContactList::measure(int group, const Vec3* p, const Vec3* ls, const double* big,
                                    const double* small) const {
  const Group& g = groups_[group];
  ContactMeasure m;
  measure_part<0, 0>(g.parts[0], p, ls, big, big, m, g.touching[0]);
  measure_part<0, 1>(g.parts[1], p, ls, big, small, m, g.touching[1]);
  measure_part<1, 0>(g.parts[2], p, ls, small, big, m, g.touching[2]);
  measure_part<1, 1>(g.parts[3], p, ls, small, small, m, g.touching[3]);
  g.touching_valid = true;
  return m;
}

}  // namespace lahaut::custom
