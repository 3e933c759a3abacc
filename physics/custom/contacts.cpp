// Balloon-balloon contacts: velocity impulses, position projection, overlap measurement.
#include "custom/contacts.hpp"

#include <algorithm>
#include <cmath>

namespace lahaut::custom {

void ContactSolver::prepare(const BalloonSet& b, double margin) {
  const int n = b.size();
  centre_.resize(2 * n);
  local_.resize(2 * n);
  radius_.resize(2 * n);
  for (int i = 0; i < n; ++i) {
    local_[2 * i] = Vec3{0.0};
    local_[2 * i + 1] = -b.u[i] * b.offset[i];
    centre_[2 * i] = b.p[i];
    centre_[2 * i + 1] = b.p[i] + local_[2 * i + 1];
    radius_[2 * i] = b.radius[i];
    radius_[2 * i + 1] = b.small_radius[i];
  }
  grid_.find_pairs(centre_, radius_, margin, pairs_);
  // The two spheres of one balloon overlap by design.
  pairs_.erase(std::remove_if(pairs_.begin(), pairs_.end(),
                              [](const SpherePair& q) { return (q.a >> 1) == (q.b >> 1); }),
               pairs_.end());
}

void ContactSolver::solve_velocities(BalloonSet& b, double restitution) const {
  for (const SpherePair& q : pairs_) {
    const int ia = q.a >> 1, ib = q.b >> 1;
    const Vec3 d = (b.p[ib] + local_[q.b]) - (b.p[ia] + local_[q.a]);
    const double ra = radius_[q.a], rb = radius_[q.b];
    const double touch = ra + rb + kTouchTolerance * std::min(ra, rb);
    const double d2 = d.x * d.x + d.y * d.y + d.z * d.z;
    if (d2 >= touch * touch || d2 < 1e-24) continue;
    const Vec3 nrm = d / std::sqrt(d2);
    const Vec3 dv = b.v[ib] - b.v[ia];
    const double vn = dv.x * nrm.x + dv.y * nrm.y + dv.z * nrm.z;
    if (vn >= 0.0) continue;  // separating
    // Equal masses: each gets half of -(1 + e) vn. The normal relative speed goes from -|vn| to
    // e |vn|, so kinetic energy cannot grow for e <= 1, and the impulses cancel (momentum kept).
    const Vec3 j = (0.5 * (1.0 + restitution) * vn) * nrm;
    b.v[ia] += j;
    b.v[ib] -= j;
  }
}

void ContactSolver::project_positions(BalloonSet& b) const {
  for (const SpherePair& q : pairs_) {
    const int ia = q.a >> 1, ib = q.b >> 1;
    const Vec3 d = (b.p[ib] + local_[q.b]) - (b.p[ia] + local_[q.a]);
    const double rr = radius_[q.a] + radius_[q.b];
    const double d2 = d.x * d.x + d.y * d.y + d.z * d.z;
    if (d2 >= rr * rr) continue;
    const double dist = std::sqrt(d2);
    // Coincident centres: any direction will do, pick up.
    const Vec3 nrm = dist > 1e-12 ? d / dist : Vec3{0.0, 1.0, 0.0};
    const Vec3 half = (0.5 * (rr - dist)) * nrm;
    b.p[ia] -= half;
    b.p[ib] += half;
  }
}

ContactMeasure ContactSolver::measure(const BalloonSet& b) const {
  ContactMeasure m;
  for (const SpherePair& q : pairs_) {
    const int ia = q.a >> 1, ib = q.b >> 1;
    // Fresh centres: the axes may have turned since prepare().
    const Vec3 ca = (q.a & 1) ? b.small_centre(ia) : b.p[ia];
    const Vec3 cb = (q.b & 1) ? b.small_centre(ib) : b.p[ib];
    const double ra = radius_[q.a], rb = radius_[q.b];
    const double rmin = std::min(ra, rb);
    const Vec3 d = cb - ca;
    const double touch = ra + rb + kTouchTolerance * rmin;
    const double d2 = d.x * d.x + d.y * d.y + d.z * d.z;
    if (d2 > touch * touch) continue;
    const double gap = std::sqrt(d2) - ra - rb;
    ++m.contacts;
    if (-gap > m.max_penetration) m.max_penetration = -gap;
    if (-gap / rmin > m.max_penetration_ratio) m.max_penetration_ratio = -gap / rmin;
  }
  return m;
}

}  // namespace lahaut::custom
