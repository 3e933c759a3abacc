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
void velocities(const std::vector<ContactList::Pair>& pairs, const std::vector<uint32_t>* touching,
                const Vec3* p, Vec3* v, const Vec3* ls, double restitution) {
  const double k = 0.5 * (1.0 + restitution);
  if (touching) {
    for (uint32_t i : *touching) velocity<KA, KB>(pairs[i], p, v, ls, k);
    return;
  }
  for (const ContactList::Pair& q : pairs) velocity<KA, KB>(q, p, v, ls, k);
}

template <int KA, int KB>
void positions(const std::vector<ContactList::Pair>& pairs, Vec3* p, Vec3* v, const Vec3* ls,
               const uint8_t* tethered, double inv_h) {
  for (const ContactList::Pair& q : pairs) {
    Vec3 d = centre<KB>(p, ls, q.b) - centre<KA>(p, ls, q.a);
    const double rr = q.rr;
    double d2 = dot(d, d);
    if (d2 >= rr * rr) continue;
    if (d2 < 1e-24) d = Vec3{0.0, 1e-12, 0.0}, d2 = 1e-24;  // coincident: any direction, pick up
    const double dist = std::sqrt(d2);
    const Vec3 nrm = d * (1.0 / dist);
    const double depth = rr - dist;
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
}

template <int KA, int KB>
void measure_part(const std::vector<ContactList::Pair>& pairs, const Vec3* p, const Vec3* ls,
                  const double* ra, const double* rb, ContactMeasure& out,
                  std::vector<uint32_t>& touching) {
  // Locals, not `out`: the compiler would otherwise store the count on every pair.
  int contacts = 0;
  double depth_max = out.max_penetration, ratio_max = out.max_penetration_ratio;
  touching.resize(pairs.size());
  uint32_t* t = touching.data();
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
  touching.resize(contacts);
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
  touching_valid_ = false;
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
  assign(slots, found_, big, small);
}

void ContactList::assign(int slots, const std::vector<SpherePair>& found, const double* big,
                         const double* small) {
  // Counting sort by part, then by first slot: a sweep of a part walks the slots in their
  // (spatial) order.
  count_.assign(4 * static_cast<size_t>(slots) + 1, 0);
  auto key = [&](const SpherePair& q) { return ((q.a & 1) * 2 + (q.b & 1)) * slots + (q.a >> 1); };
  for (const SpherePair& q : found)
    if ((q.a >> 1) != (q.b >> 1)) ++count_[key(q) + 1];  // a balloon's own spheres overlap by design
  for (size_t k = 0; k + 1 < count_.size(); ++k) count_[k + 1] += count_[k];
  std::array<size_t, 5> part_start;
  for (int k = 0; k <= 4; ++k) part_start[k] = count_[static_cast<size_t>(k) * slots];
  sorted_.resize(part_start[4]);
  for (const SpherePair& q : found) {
    if ((q.a >> 1) == (q.b >> 1)) continue;
    const double ra = (q.a & 1) ? small[q.a >> 1] : big[q.a >> 1];
    const double rb = (q.b & 1) ? small[q.b >> 1] : big[q.b >> 1];
    sorted_[count_[key(q)]++] = {q.a >> 1, q.b >> 1, ra + rb, ra + rb + kTouchTolerance * std::min(ra, rb)};
  }
  touching_valid_ = false;
  for (int k = 0; k < 4; ++k)
    parts_[k].assign(sorted_.begin() + part_start[k], sorted_.begin() + part_start[k + 1]);
}

void ContactList::solve_velocities(Vec3* p, Vec3* v, const Vec3* ls, double restitution) const {
  auto t = [&](int k) { return touching_valid_ ? &touching_[k] : nullptr; };
  velocities<0, 0>(parts_[0], t(0), p, v, ls, restitution);
  velocities<0, 1>(parts_[1], t(1), p, v, ls, restitution);
  velocities<1, 0>(parts_[2], t(2), p, v, ls, restitution);
  velocities<1, 1>(parts_[3], t(3), p, v, ls, restitution);
}

void ContactList::project_positions(Vec3* p, Vec3* v, const Vec3* ls, const uint8_t* tethered,
                                    double h) const {
  touching_valid_ = false;
  const double inv_h = h > 0.0 ? 1.0 / h : 0.0;
  positions<0, 0>(parts_[0], p, v, ls, tethered, inv_h);
  positions<0, 1>(parts_[1], p, v, ls, tethered, inv_h);
  positions<1, 0>(parts_[2], p, v, ls, tethered, inv_h);
  positions<1, 1>(parts_[3], p, v, ls, tethered, inv_h);
}

ContactMeasure ContactList::measure(const Vec3* p, const Vec3* ls, const double* big,
                                    const double* small) const {
  ContactMeasure m;
  measure_part<0, 0>(parts_[0], p, ls, big, big, m, touching_[0]);
  measure_part<0, 1>(parts_[1], p, ls, big, small, m, touching_[1]);
  measure_part<1, 0>(parts_[2], p, ls, small, big, m, touching_[2]);
  measure_part<1, 1>(parts_[3], p, ls, small, small, m, touching_[3]);
  touching_valid_ = true;
  return m;
}

}  // namespace lahaut::custom
