// Balloon-balloon contacts: the Verlet list, velocity impulses, position projection, overlap
// measurement.
#include "custom/contacts.hpp"

#include <algorithm>
#include <cmath>

namespace lahaut::custom {
namespace {

inline double dot(const Vec3& a, const Vec3& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }

}  // namespace

void ContactSolver::prepare(const BalloonSet& b, const Vec3& house_p, double h) {
  const int n = b.size();
  const size_t ns = 2 * static_cast<size_t>(n);
  local_.resize(ns);
  radius_.resize(ns);
  double r_max = 0.0, v_max2 = 0.0, worst = 0.0;
  const bool check = valid_ && built_.size() == ns;
  for (int i = 0; i < n; ++i) {
    local_[2 * i] = Vec3{0.0};
    local_[2 * i + 1] = -b.u[i] * b.offset[i];
    radius_[2 * i] = b.radius[i];
    radius_[2 * i + 1] = b.small_radius[i];
    r_max = std::max(r_max, b.radius[i]);
    const double v2 = dot(b.v[i], b.v[i]);
    v_max2 = std::max(v_max2, v2);
    if (check) {
      // How far each sphere may have come from where the list saw it, by the end of this substep.
      const Vec3 rel = b.p[i] - house_p;
      const Vec3 d0 = rel - built_[2 * i];
      const Vec3 d1 = rel + local_[2 * i + 1] - built_[2 * i + 1];
      const double moved = std::sqrt(std::max(dot(d0, d0), dot(d1, d1))) + h * std::sqrt(v2);
      // Written so that a NaN makes the list stale.
      if (!(moved <= worst)) worst = moved;
    }
  }
  if (check && worst <= allowed_) return;

  // Wide enough for the skin, and for the fastest balloon to cover this substep twice over.
  const double tol = kTouchTolerance * r_max;
  double margin = std::max(kSkin * r_max, 2.4 * h * std::sqrt(v_max2) + tol);
  margin = std::min(margin, 2.0 * r_max);
  if (!std::isfinite(margin)) margin = kSkin * r_max;
  rebuild(b, house_p, margin);
  // A pair left out was margin beyond touching: both spheres together must not close that gap,
  // with some room for what projection moves them.
  allowed_ = 0.45 * (margin - tol);
}

void ContactSolver::rebuild(const BalloonSet& b, const Vec3& house_p, double margin) {
  const size_t ns = local_.size();
  centre_.resize(ns);
  built_.resize(ns);
  for (size_t s = 0; s < ns; ++s) {
    centre_[s] = b.p[s >> 1] + local_[s];
    built_[s] = centre_[s] - house_p;
  }
  grid_.find_pairs(centre_, radius_, margin, found_);
  pairs_.clear();
  for (const SpherePair& q : found_) {
    // The two spheres of one balloon overlap by design.
    if ((q.a >> 1) == (q.b >> 1)) continue;
    pairs_.push_back({q.a, q.b, radius_[q.a] + radius_[q.b]});
  }
  valid_ = true;
  ++rebuilds_;
}

void ContactSolver::solve_velocities(BalloonSet& b, double restitution) const {
  Vec3* p = b.p.data();
  Vec3* v = b.v.data();
  const Vec3* local = local_.data();
  const double* radius = radius_.data();
  for (const Pair& q : pairs_) {
    const int ia = q.a >> 1, ib = q.b >> 1;
    const Vec3 d = (p[ib] + local[q.b]) - (p[ia] + local[q.a]);
    const double touch = q.rr + kTouchTolerance * std::min(radius[q.a], radius[q.b]);
    const double d2 = dot(d, d);
    if (d2 >= touch * touch || d2 < 1e-24) continue;
    const Vec3 nrm = d / std::sqrt(d2);
    const double vn = dot(v[ib] - v[ia], nrm);
    if (vn >= 0.0) continue;  // separating
    // Equal masses: each gets half of -(1 + e) vn. The normal relative speed goes from -|vn| to
    // e |vn|, so kinetic energy cannot grow for e <= 1, and the impulses cancel (momentum kept).
    const Vec3 j = (0.5 * (1.0 + restitution) * vn) * nrm;
    v[ia] += j;
    v[ib] -= j;
  }
}

void ContactSolver::project_positions(BalloonSet& b, double h) const {
  Vec3* p = b.p.data();
  Vec3* v = b.v.data();
  const Vec3* local = local_.data();
  const double inv_h = h > 0.0 ? 1.0 / h : 0.0;
  for (const Pair& q : pairs_) {
    const int ia = q.a >> 1, ib = q.b >> 1;
    const Vec3 d = (p[ib] + local[q.b]) - (p[ia] + local[q.a]);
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
    const double vn = dot(v[ib] - v[ia], nrm);
    if (vn < 0.0) {
      const Vec3 j = (0.5 * std::min(depth * inv_h, -vn)) * nrm;
      v[ia] -= j;
      v[ib] += j;
    }
  }
}

ContactMeasure ContactSolver::measure(const BalloonSet& b) const {
  ContactMeasure m;
  for (const Pair& q : pairs_) {
    const int ia = q.a >> 1, ib = q.b >> 1;
    // Fresh centres: the axes may have turned since prepare().
    const Vec3 ca = (q.a & 1) ? b.small_centre(ia) : b.p[ia];
    const Vec3 cb = (q.b & 1) ? b.small_centre(ib) : b.p[ib];
    const double ra = radius_[q.a], rb = radius_[q.b];
    const double rmin = std::min(ra, rb);
    const Vec3 d = cb - ca;
    const double touch = ra + rb + kTouchTolerance * rmin;
    const double d2 = dot(d, d);
    if (d2 > touch * touch) continue;
    const double gap = std::sqrt(d2) - ra - rb;
    ++m.contacts;
    if (-gap > m.max_penetration) m.max_penetration = -gap;
    if (-gap / rmin > m.max_penetration_ratio) m.max_penetration_ratio = -gap / rmin;
  }
  return m;
}

}  // namespace lahaut::custom
