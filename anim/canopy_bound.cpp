#include "anim/canopy_bound.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <glm/common.hpp>
#include <utility>

namespace lahaut::anim {
namespace {

// Sorts keys whose low `skip` bits are an index already in increasing order: a stable LSD radix
// sort on the bits above it, 11 at a time, skipping a digit that every key shares (a canopy
// spans a few group cells, so most digits are). The result is std::sort's, at a fraction of its
// cost (the bound is rebuilt every step for 10,000 balloons and more).
void sort_keys(std::vector<uint64_t>& keys, std::vector<uint64_t>& tmp, int skip) {
  constexpr int kBits = 11;
  constexpr size_t kBuckets = size_t{1} << kBits;
  tmp.resize(keys.size());
  std::array<uint32_t, kBuckets> count;
  for (int shift = skip; shift < 64; shift += kBits) {
    std::fill(count.begin(), count.end(), 0u);
    for (uint64_t k : keys) ++count[(k >> shift) & (kBuckets - 1)];
    if (*std::max_element(count.begin(), count.end()) == keys.size()) continue;
    uint32_t sum = 0;
    for (uint32_t& c : count) sum += std::exchange(c, sum);
    for (uint64_t k : keys) tmp[count[(k >> shift) & (kBuckets - 1)]++] = k;
    keys.swap(tmp);
  }
}

}  // namespace

Sphere CanopyBound::enclose(std::span<const Sphere> spheres) {
  Sphere out;
  if (spheres.empty()) return out;
  glm::vec3 c(0.0f);
  for (const Sphere& s : spheres) c += s.centre;
  c /= static_cast<float>(spheres.size());
  float r = 0.0f;
  for (const Sphere& s : spheres) r = std::max(r, glm::length(s.centre - c) + s.radius);
  return {c, r};
}

void CanopyBound::build(std::span<const Sphere> balloons, float cell, int group) {
  leaves_.clear();
  groups_.clear();
  keys_.clear();
  root_ = Sphere{};
  if (balloons.empty()) return;
  group = std::clamp(group, 1, 8);
  cell = std::max(cell, 1e-3f);
  glm::vec3 lo = balloons[0].centre;
  for (const Sphere& b : balloons) lo = glm::min(lo, b.centre);

  // Sort the balloons by (group cell, leaf cell within the group); the low 20 bits keep the
  // balloon's index so equal cells stay in input order (deterministic) and can be read back.
  constexpr uint64_t kAxis = (1u << 13) - 1;  // group cells per axis
  const auto n = static_cast<uint32_t>(std::min<size_t>(balloons.size(), 1u << 20));
  keys_.resize(n);
  for (uint32_t i = 0; i < n; ++i) {
    uint64_t g[3], l[3];
    for (int a = 0; a < 3; ++a) {
      double c = std::floor((balloons[i].centre[a] - lo[a]) / cell);
      if (!(c >= 0.0)) c = 0.0;  // NaN
      const auto leaf = static_cast<uint64_t>(std::clamp(c, 0.0, double(kAxis * group)));
      g[a] = std::min<uint64_t>(leaf / group, kAxis);
      l[a] = leaf % group;
    }
    const uint64_t gkey = (g[2] << 26) | (g[1] << 13) | g[0];
    const uint64_t lkey = (l[2] << 6) | (l[1] << 3) | l[0];
    keys_[i] = (gkey << 29) | (lkey << 20) | i;
  }
  sort_keys(keys_, sorted_, 20);

  members_.resize(n);
  for (uint32_t k = 0; k < n; ++k) members_[k] = balloons[keys_[k] & ((1u << 20) - 1)];
  root_ = enclose(members_);
  uint32_t k = 0;
  while (k < n) {
    const uint64_t gkey = keys_[k] >> 29;
    uint32_t g_end = k;
    while (g_end < n && (keys_[g_end] >> 29) == gkey) ++g_end;
    Group grp{enclose(std::span(members_).subspan(k, g_end - k)),
              static_cast<uint32_t>(leaves_.size()), 0};
    uint32_t j = k;
    while (j < g_end) {
      const uint64_t lkey = keys_[j] >> 20;
      uint32_t l_end = j;
      while (l_end < g_end && (keys_[l_end] >> 20) == lkey) ++l_end;
      leaves_.push_back(enclose(std::span(members_).subspan(j, l_end - j)));
      j = l_end;
    }
    grp.last = static_cast<uint32_t>(leaves_.size());
    groups_.push_back(grp);
    k = g_end;
  }
}

bool CanopyBound::ray(const glm::vec3& origin, const glm::vec3& dir, float t_max, float inflate,
                      float& t_hit, glm::vec3& centre) const {
  if (leaves_.empty()) return false;
  float t;
  if (!ray_sphere(origin, dir, {root_.centre, root_.radius + inflate}, t_max, t)) return false;
  bool hit = false;
  float best = t_max;
  for (const Group& g : groups_) {
    if (!ray_sphere(origin, dir, {g.bound.centre, g.bound.radius + inflate}, best, t)) continue;
    for (uint32_t i = g.first; i < g.last; ++i) {
      const Sphere& s = leaves_[i];
      if (ray_sphere(origin, dir, {s.centre, s.radius + inflate}, best, t) && (!hit || t < best)) {
        hit = true;
        best = t;
        centre = s.centre;
      }
    }
  }
  if (hit) t_hit = best;
  return hit;
}

}  // namespace lahaut::anim
