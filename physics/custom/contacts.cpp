// Balloon-balloon contacts: the candidate list, velocity impulses with friction, position
// projection, overlap measurement.
#include "custom/contacts.hpp"

#include <algorithm>
#include <cmath>

namespace lahaut::custom {
namespace {

inline double dot(const Vec3& a, const Vec3& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }

// The change of v_b (v_a takes its opposite) for a normal impulse jn >= 0 along n on a pair
// whose relative velocity is dv (normal part vn = dv . n), with the sliding it may stop:
// at most kFriction jn, and never more than stops it. Both the normal and the tangential
// relative speeds shrink, so the pair's kinetic energy cannot grow.
inline Vec3 impulse(const Vec3& n, double jn, const Vec3& dv, double vn) {
  Vec3 j = jn * n;
  const Vec3 vt = dv - vn * n;
  const double vt2 = dot(vt, vt);
  if (vt2 > 1e-30) {
    const double lt = std::sqrt(vt2);
    const double jt = std::min(0.5 * lt, ContactList::kFriction * jn);
    j -= (jt / lt) * vt;
  }
  return j;
}

}  // namespace

void ContactList::build(const std::vector<Vec3>& centres, const std::vector<double>& radii,
                        double margin) {
  grid_.find_pairs(centres, radii, margin, found_);
  // Counting sort by the first sphere: a sweep then walks the slots in their (spatial) order.
  const size_t ns = centres.size();
  count_.assign(ns + 1, 0);
  size_t kept = 0;
  for (const SpherePair& q : found_)
    if ((q.a >> 1) != (q.b >> 1)) ++count_[q.a + 1], ++kept;
  for (size_t s = 0; s < ns; ++s) count_[s + 1] += count_[s];
  pairs_.resize(kept);
  for (const SpherePair& q : found_) {
    if ((q.a >> 1) == (q.b >> 1)) continue;  // the two spheres of one balloon overlap by design
    const double ra = radii[q.a], rb = radii[q.b];
    pairs_[count_[q.a]++] = {q.a, q.b, ra + rb, ra + rb + kTouchTolerance * std::min(ra, rb)};
  }
}

void ContactList::solve_velocities(Vec3* p, Vec3* v, const Vec3* loc, double restitution) const {
  for (const Pair& q : pairs_) {
    const int ia = q.a >> 1, ib = q.b >> 1;
    const Vec3 d = (p[ib] + loc[q.b]) - (p[ia] + loc[q.a]);
    const double d2 = dot(d, d);
    if (d2 >= q.touch * q.touch || d2 < 1e-24) continue;
    const Vec3 nrm = d / std::sqrt(d2);
    const Vec3 dv = v[ib] - v[ia];
    const double vn = dot(dv, nrm);
    if (vn >= 0.0) continue;  // separating
    // Equal masses: each gets half of -(1 + e) vn. The normal relative speed goes from -|vn| to
    // e |vn|, so kinetic energy cannot grow for e <= 1, and the impulses cancel (momentum kept).
    const Vec3 j = impulse(nrm, -0.5 * (1.0 + restitution) * vn, dv, vn);
    v[ia] -= j;
    v[ib] += j;
  }
}

void ContactList::project_positions(Vec3* p, Vec3* v, const Vec3* loc, double h) const {
  const double inv_h = h > 0.0 ? 1.0 / h : 0.0;
  for (const Pair& q : pairs_) {
    const int ia = q.a >> 1, ib = q.b >> 1;
    const Vec3 d = (p[ib] + loc[q.b]) - (p[ia] + loc[q.a]);
    const double rr = q.rr;
    const double d2 = dot(d, d);
    if (d2 >= rr * rr) continue;
    const double dist = std::sqrt(d2);
    // Coincident centres: any direction will do, pick up.
    const Vec3 nrm = dist > 1e-12 ? d / dist : Vec3{0.0, 1.0, 0.0};
    const double depth = rr - dist;
    const Vec3 half = (0.5 * depth) * nrm;
    p[ia] -= half;
    p[ib] += half;
    // Inelastic at most: the normal relative speed goes from -|vn| toward 0, never past it.
    const Vec3 dv = v[ib] - v[ia];
    const double vn = dot(dv, nrm);
    if (vn < 0.0) {
      const Vec3 j = impulse(nrm, 0.5 * std::min(depth * inv_h, -vn), dv, vn);
      v[ia] -= j;
      v[ib] += j;
    }
  }
}

ContactMeasure ContactList::measure(const Vec3* p, const Vec3* loc, const double* radii) const {
  ContactMeasure m;
  for (const Pair& q : pairs_) {
    const Vec3 d = (p[q.b >> 1] + loc[q.b]) - (p[q.a >> 1] + loc[q.a]);
    const double d2 = dot(d, d);
    if (d2 > q.touch * q.touch) continue;
    const double gap = std::sqrt(d2) - q.rr;
    ++m.contacts;
    if (-gap > m.max_penetration) m.max_penetration = -gap;
    const double ratio = -gap / std::min(radii[q.a], radii[q.b]);
    if (ratio > m.max_penetration_ratio) m.max_penetration_ratio = ratio;
  }
  return m;
}

}  // namespace lahaut::custom
