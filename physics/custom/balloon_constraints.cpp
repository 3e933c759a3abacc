// The balloons' tether, ground and house-box constraints.
#include "custom/balloon_constraints.hpp"

#include <algorithm>
#include <cmath>
#include <glm/common.hpp>

namespace lahaut::custom {
namespace {

constexpr double kTouch = 0.01;        // of a radius: closer than this counts as touching
constexpr double kTetherTouch = 1e-4;  // of the reach: taut within this

inline double dot(const Vec3& a, const Vec3& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }

// Signed distance from the surface of sphere (c, r) to the house box, and the outward normal.
double box_gap(const Vec3& c, double r, const HouseFrame& h, Vec3& n) {
  const Vec3 lo{h.position.x - 0.5 * h.size.x, h.position.y, h.position.z - 0.5 * h.size.z};
  const Vec3 hi{h.position.x + 0.5 * h.size.x, h.position.y + h.size.y,
                h.position.z + 0.5 * h.size.z};
  // Most balloons fly well clear of the house: skip them cheaply.
  const double far = r + 1.0;
  if (c.y > hi.y + far || c.x > hi.x + far || c.x < lo.x - far || c.z > hi.z + far ||
      c.z < lo.z - far || c.y < lo.y - far) {
    n = Vec3{0.0, 1.0, 0.0};
    return 1.0;
  }
  const Vec3 q = glm::clamp(c, lo, hi);
  const Vec3 d = c - q;
  const double d2 = dot(d, d);
  if (d2 > 0.0) {
    const double dist = std::sqrt(d2);
    n = d / dist;
    return dist - r;
  }
  // Centre inside: leave through the nearest face, but not through the floor of a house that
  // stands on the ground (the ground would only push it back in).
  const double f[6] = {c.x - lo.x, hi.x - c.x, c.y - lo.y, hi.y - c.y, c.z - lo.z, hi.z - c.z};
  const Vec3 fn[6] = {{-1, 0, 0}, {1, 0, 0}, {0, -1, 0}, {0, 1, 0}, {0, 0, -1}, {0, 0, 1}};
  const bool grounded = lo.y <= h.ground + r;
  int k = 0;
  for (int i = 1; i < 6; ++i)
    if (f[i] < f[k] && !(i == 2 && grounded)) k = i;
  n = fn[k];
  return -f[k] - r;
}

// Removes the approaching normal velocity (relative to `base`) of a sphere touching a surface.
inline void stop_approach(Vec3& v, const Vec3& n, const Vec3& base) {
  const double vn = dot(v - base, n);
  if (vn < 0.0) v -= vn * n;
}

}  // namespace

void solve_world_velocities(BalloonSet& b, const HouseFrame& house) {
  const int n = b.size();
  for (int i = 0; i < n; ++i) {
    const Vec3 c[2] = {b.p[i], b.small_centre(i)};
    const double r[2] = {b.radius[i], b.small_radius[i]};
    for (int s = 0; s < 2; ++s) {
      if (c[s].y - r[s] - house.ground <= kTouch * r[s] && b.v[i].y < 0.0) b.v[i].y = 0.0;
      Vec3 nrm;
      if (box_gap(c[s], r[s], house, nrm) <= kTouch * r[s])
        stop_approach(b.v[i], nrm, house.velocity);
    }
    if (b.attached[i]) {
      const Vec3 d = b.p[i] - (house.position + b.anchor[i]);
      const double dist = std::sqrt(dot(d, d));
      if (dist >= b.reach[i] * (1.0 - kTetherTouch) && dist > 1e-12) {
        // Taut: no outward speed relative to the anchor (the house carries the balloon along).
        const Vec3 u = d / dist;
        const double vr = dot(b.v[i] - house.velocity, u);
        if (vr > 0.0) b.v[i] -= vr * u;
      }
    }
  }
}

void project_world_positions(BalloonSet& b, const HouseFrame& house, double h) {
  const int n = b.size();
  const double inv_h = h > 0.0 ? 1.0 / h : 0.0;
  for (int i = 0; i < n; ++i) {
    // Each projection also takes away the approach that caused it, up to the approach itself
    // (inelastic at most), as the contacts do: see contacts.hpp.
    const Vec3 ls = -b.u[i] * b.offset[i];
    for (int s = 0; s < 2; ++s) {
      const double cy = s == 0 ? b.p[i].y : b.p[i].y + ls.y;
      const double r = s == 0 ? b.radius[i] : b.small_radius[i];
      const double below = house.ground + r - cy;
      if (below > 0.0) {
        b.p[i].y += below;
        if (b.v[i].y < 0.0) b.v[i].y += std::min(below * inv_h, -b.v[i].y);
      }
    }
    for (int s = 0; s < 2; ++s) {
      const Vec3 c = s == 0 ? b.p[i] : b.p[i] + ls;
      const double r = s == 0 ? b.radius[i] : b.small_radius[i];
      Vec3 nrm;
      const double gap = box_gap(c, r, house, nrm);
      if (gap < 0.0) {
        b.p[i] -= gap * nrm;
        const double vn = dot(b.v[i] - house.velocity, nrm);
        if (vn < 0.0) b.v[i] += std::min(-gap * inv_h, -vn) * nrm;
      }
    }
    if (b.attached[i]) {
      const Vec3 a = house.position + b.anchor[i];
      const Vec3 d = b.p[i] - a;
      const double dist2 = dot(d, d);
      const double reach = b.reach[i];
      if (dist2 > reach * reach) {
        const double dist = std::sqrt(dist2);
        const Vec3 u = d / dist;
        b.p[i] = a + u * reach;
        const double vr = dot(b.v[i] - house.velocity, u);
        if (vr > 0.0) b.v[i] -= std::min((dist - reach) * inv_h, vr) * u;
      }
    }
  }
}

}  // namespace lahaut::custom
