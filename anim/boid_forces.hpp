// The flock's force formulas, one small function each, so a test can check every one of them
// against its formula on hand-placed birds. Unit masses: a force is an acceleration.
#pragma once

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

namespace lahaut::anim::boids {

// Toward the flock's real centre (the original divided with integers and pulled toward the origin).
inline glm::vec3 cohesion(const glm::vec3& p, const glm::vec3& centre, float lambda) {
  return lambda * (centre - p);
}

// Weight of a neighbour at distance d: 1 closer than delta (the original's "close" birds),
// far_weight beyond (the original's 0.25), fading smoothly (smoothstep) to 0 at radius.
inline float neighbour_weight(float d, float delta, float radius, float far_weight) {
  if (d <= delta) return 1.0f;
  if (d >= radius) return 0.0f;
  const float x = (d - delta) / (radius - delta);
  return far_weight * (1.0f - x * x * (3.0f - 2.0f * x));
}

// Sums over the neighbours j of one bird (p, v), at distance d_j and with weight w_j.
struct NeighbourSums {
  glm::vec3 push{0.0f};      // sum over d_j < delta of (delta - d_j) (p - p_j) / d_j
  glm::vec3 velocity{0.0f};  // sum w_j (v_j - v)
  float weight = 0.0f;       // sum w_j
  void add(float w, float d, float delta, const glm::vec3& p, const glm::vec3& v,
           const glm::vec3& pj, const glm::vec3& vj) {
    if (d < delta && d > 1e-6f) push += ((delta - d) / d) * (p - pj);  // coincident: no direction
    velocity += w * (vj - v);
    weight += w;
  }
};

// Away from every neighbour closer than delta, lambda (delta - d) each, summed: a soft spring
// that vanishes at delta, so nothing jumps as a bird crosses it (why the original weighted
// farther birds 0.25), and that adds up in a crowd, so a big flock keeps its spacing. (The
// original's lambda (p - c_close), toward the barycentre, is weakest for the closest pairs and
// does not grow with the crowd: dense flocks collapsed onto themselves.)
inline glm::vec3 separation(const NeighbourSums& s, float lambda) { return lambda * s.push; }

// Toward the neighbours' weighted mean velocity: lambda (mean_v - v), same weighting.
inline glm::vec3 alignment(const NeighbourSums& s, float lambda) {
  return lambda * s.velocity / std::max(1.0f, s.weight);
}

// The original's attraction-repulsion profile log(d/dc) + (d/dc)^2. Note: it changes sign at
// d = 0.6529 dc (where log x = -x^2), not at dc; the original's text says "repulsive closer than
// dc".
inline float house_profile(float d, float dc) {
  const float x = d / dc;
  return std::log(x) + x * x;
}
inline constexpr float kHouseProfileZero = 0.65291864f;  // x with log(x) + x^2 = 0

// lambda * profile(d) * u, u the unit vector from the bird toward the house anchor.
inline glm::vec3 house_attraction(const glm::vec3& p, const glm::vec3& anchor, float lambda,
                                  float dc, float d_min) {
  const glm::vec3 to = anchor - p;
  const float d = glm::length(to);
  if (d < 1e-6f) return glm::vec3(0.0f);
  return (lambda * house_profile(std::max(d, d_min), dc) / d) * to;
}

inline glm::vec3 house_alignment(const glm::vec3& v, const glm::vec3& v_house, float lambda) {
  return lambda * (v_house - v);
}

// Upward, inversely proportional to the height above the ground (clamped at h_min).
inline glm::vec3 ground_repulsion(const glm::vec3& p, float ground, float lambda, float h_min) {
  return {0.0f, lambda / std::max(p.y - ground, h_min), 0.0f};
}

// The part of f across the unit direction dir (what steers without braking).
inline glm::vec3 lateral(const glm::vec3& f, const glm::vec3& dir) {
  return f - glm::dot(f, dir) * dir;
}

// Clamp the speed to [v_min, v_max]; a (near) zero velocity is left as it is.
inline glm::vec3 limit_speed(const glm::vec3& v, float v_min, float v_max) {
  const float s = glm::length(v);
  if (s > v_max) return v * (v_max / s);
  if (s < v_min && s > 1e-6f) return v * (v_min / s);
  return v;
}

// Steer-to-avoid: an obstacle is hit t ahead along the unit forward, within the look-ahead L.
// The push is across forward, toward `away` (any vector pointing away from the obstacle; only
// its part across forward counts; `fallback` is used when that part vanishes, e.g. head-on),
// with magnitude weight (1 - t/L) (speed / max_speed): the turn rate it gives,
// weight (1 - t/L) / max_speed, does not grow for slow birds.
inline glm::vec3 avoid_steer(const glm::vec3& forward, float speed, float t, float look,
                             const glm::vec3& away, const glm::vec3& fallback, float weight,
                             float max_speed) {
  glm::vec3 side = lateral(away, forward);
  float len = glm::length(side);
  if (len < 1e-4f * std::max(1.0f, glm::length(away))) {
    side = lateral(fallback, forward);
    len = glm::length(side);
    if (len < 1e-6f) return glm::vec3(0.0f);
  }
  const float urgency = std::clamp(1.0f - t / look, 0.0f, 1.0f);
  return (weight * urgency * (speed / max_speed) / len) * side;
}

}  // namespace lahaut::anim::boids
