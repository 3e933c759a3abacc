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

template <int KA, int KB>
void velocities(const std::vector<ContactList::Pair>& pairs, const Vec3* p, Vec3* v, const Vec3* ls,
                double restitution) {
  const double k = 0.5 * (1.0 + restitution);
  for (const ContactList::Pair& q : pairs) {
    const Vec3 d = centre<KB>(p, ls, q.b) - centre<KA>(p, ls, q.a);
    const double d2 = dot(d, d);
    if (d2 >= q.touch * q.touch || d2 < 1e-24) continue;
    const Vec3 dv = v[q.b] - v[q.a];
    const double dvn = dot(dv, d);
    if (dvn >= 0.0) continue;  // separating
    // Equal masses: each gets half of -(1 + e) vn. The normal relative speed goes from -|vn| to
    // e |vn|, so kinetic energy cannot grow for e <= 1, and the impulses cancel (momentum kept).
    const Vec3 j = (k * dvn / d2) * d;
    v[q.a] += j;
    v[q.b] -= j;
  }
}

template <int KA, int KB>
void positions(const std::vector<ContactList::Pair>& pairs, Vec3* p, Vec3* v, const Vec3* ls,
               double inv_h) {
  for (const ContactList::Pair& q : pairs) {
    const Vec3 d = centre<KB>(p, ls, q.b) - centre<KA>(p, ls, q.a);
    const double rr = q.rr;
    const double d2 = dot(d, d);
    if (d2 >= rr * rr) continue;
    const double dist = std::sqrt(d2);
    // Coincident centres: any direction will do, pick up.
    const Vec3 nrm = dist > 1e-12 ? d * (1.0 / dist) : Vec3{0.0, 1.0, 0.0};
    const double depth = rr - dist;
    const Vec3 half = (0.5 * depth) * nrm;
    p[q.a] -= half;
    p[q.b] += half;
    // Inelastic at most: the normal relative speed goes from -|vn| toward 0, never past it.
    const double vn = dot(v[q.b] - v[q.a], nrm);
    if (vn < 0.0) {
      const Vec3 j = (0.5 * std::min(depth * inv_h, -vn)) * nrm;
      v[q.a] -= j;
      v[q.b] += j;
    }
  }
}

template <int KA, int KB>
void measure_part(const std::vector<ContactList::Pair>& pairs, const Vec3* p, const Vec3* ls,
                  const double* ra, const double* rb, ContactMeasure& out) {
  // Locals, not `out`: the compiler would otherwise store the count on every pair.
  int contacts = 0;
  double depth_max = out.max_penetration, ratio_max = out.max_penetration_ratio;
  for (const ContactList::Pair& q : pairs) {
    const Vec3 d = centre<KB>(p, ls, q.b) - centre<KA>(p, ls, q.a);
    const double d2 = dot(d, d);
    contacts += d2 <= q.touch * q.touch;
    if (d2 >= q.rr * q.rr) continue;
    const double depth = q.rr - std::sqrt(d2);
    depth_max = std::max(depth_max, depth);
    ratio_max = std::max(ratio_max, depth / std::min(ra[q.a], rb[q.b]));
  }
  out.contacts += contacts;
  out.max_penetration = depth_max;
  out.max_penetration_ratio = ratio_max;
}

}  // namespace

int ContactList::size() const {
  size_t n = 0;
  for (const auto& part : parts_) n += part.size();
  return static_cast<int>(n);
}

void ContactList::clear() {
  for (auto& part : parts_) part.clear();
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

  // Counting sort by part, then by first slot: a sweep of a part walks the slots in their
  // (spatial) order.
  count_.assign(4 * static_cast<size_t>(slots) + 1, 0);
  auto key = [&](const SpherePair& q) { return ((q.a & 1) * 2 + (q.b & 1)) * slots + (q.a >> 1); };
  for (const SpherePair& q : found_)
    if ((q.a >> 1) != (q.b >> 1)) ++count_[key(q) + 1];  // a balloon's own spheres overlap by design
  for (size_t k = 0; k + 1 < count_.size(); ++k) count_[k + 1] += count_[k];
  std::array<size_t, 5> part_start;
  for (int k = 0; k <= 4; ++k) part_start[k] = count_[static_cast<size_t>(k) * slots];
  sorted_.resize(part_start[4]);
  for (const SpherePair& q : found_) {
    if ((q.a >> 1) == (q.b >> 1)) continue;
    const double ra = radii_[q.a], rb = radii_[q.b];
    sorted_[count_[key(q)]++] = {q.a >> 1, q.b >> 1, ra + rb, ra + rb + kTouchTolerance * std::min(ra, rb)};
  }
  // Sweep order: kStreams stretches of each part, one pair from each in turn.
  for (int k = 0; k < 4; ++k) {
    const size_t lo = part_start[k], len = part_start[k + 1] - lo;
    std::vector<Pair>& out = parts_[k];
    out.resize(len);
    const size_t stretch = (len + kStreams - 1) / kStreams;
    size_t w = 0;
    for (size_t i = 0; i < stretch; ++i)
      for (int s = 0; s < kStreams; ++s)
        if (s * stretch + i < len) out[w++] = sorted_[lo + s * stretch + i];
  }
}

void ContactList::solve_velocities(Vec3* p, Vec3* v, const Vec3* ls, double restitution) const {
  velocities<0, 0>(parts_[0], p, v, ls, restitution);
  velocities<0, 1>(parts_[1], p, v, ls, restitution);
  velocities<1, 0>(parts_[2], p, v, ls, restitution);
  velocities<1, 1>(parts_[3], p, v, ls, restitution);
}

void ContactList::project_positions(Vec3* p, Vec3* v, const Vec3* ls, double h) const {
  const double inv_h = h > 0.0 ? 1.0 / h : 0.0;
  positions<0, 0>(parts_[0], p, v, ls, inv_h);
  positions<0, 1>(parts_[1], p, v, ls, inv_h);
  positions<1, 0>(parts_[2], p, v, ls, inv_h);
  positions<1, 1>(parts_[3], p, v, ls, inv_h);
}

ContactMeasure ContactList::measure(const Vec3* p, const Vec3* ls, const double* big,
                                    const double* small) const {
  ContactMeasure m;
  measure_part<0, 0>(parts_[0], p, ls, big, big, m);
  measure_part<0, 1>(parts_[1], p, ls, big, small, m);
  measure_part<1, 0>(parts_[2], p, ls, small, big, m);
  measure_part<1, 1>(parts_[3], p, ls, small, small, m);
  return m;
}

}  // namespace lahaut::custom
