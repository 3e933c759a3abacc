// Ray and point tests against the flock's obstacles (the house box, balloon spheres).
#pragma once

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

namespace lahaut::anim {

struct Sphere {
  glm::vec3 centre{0.0f};
  float radius = 0.0f;
};

struct Box {
  glm::vec3 lo{0.0f}, hi{0.0f};
  bool contains(const glm::vec3& p) const {
    return p.x > lo.x && p.x < hi.x && p.y > lo.y && p.y < hi.y && p.z > lo.z && p.z < hi.z;
  }
  glm::vec3 centre() const { return 0.5f * (lo + hi); }
  Box inflated(float m) const { return {lo - glm::vec3(m), hi + glm::vec3(m)}; }
};

// First t in [0, t_max] where origin + t dir enters the box (0 when it starts inside); dir
// need not be unit. Returns false when the segment misses it.
inline bool ray_box(const glm::vec3& origin, const glm::vec3& dir, const Box& b, float t_max,
                    float& t_hit) {
  float t0 = 0.0f, t1 = t_max;
  for (int a = 0; a < 3; ++a) {
    if (std::abs(dir[a]) < 1e-12f) {
      if (origin[a] < b.lo[a] || origin[a] > b.hi[a]) return false;
      continue;
    }
    const float inv = 1.0f / dir[a];
    float ta = (b.lo[a] - origin[a]) * inv, tb = (b.hi[a] - origin[a]) * inv;
    if (ta > tb) std::swap(ta, tb);
    t0 = std::max(t0, ta);
    t1 = std::min(t1, tb);
    if (t0 > t1) return false;
  }
  t_hit = t0;
  return true;
}

// Same for a sphere and a unit dir.
inline bool ray_sphere(const glm::vec3& origin, const glm::vec3& dir, const Sphere& s, float t_max,
                       float& t_hit) {
  const glm::vec3 m = origin - s.centre;
  const float c = glm::dot(m, m) - s.radius * s.radius;
  if (c <= 0.0f) {
    t_hit = 0.0f;
    return true;
  }
  const float b = glm::dot(m, dir);
  if (b > 0.0f) return false;  // outside and moving away
  const float disc = b * b - c;
  if (disc < 0.0f) return false;
  const float t = -b - std::sqrt(disc);
  if (t > t_max) return false;
  t_hit = std::max(t, 0.0f);
  return true;
}

}  // namespace lahaut::anim
